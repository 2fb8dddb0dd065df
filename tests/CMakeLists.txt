# SPDX-License-Identifier: GPL-3.0-or-later
find_package(GTest REQUIRED)
include(GoogleTest)
set(BRISANCE_PYTHON /usr/bin/python3 CACHE FILEPATH "Debian python with numpy and meshio")

# Every test runs on one OpenMP thread (ctest -j runs several at once; a test that checks the
# threaded paths sets its own thread count), and idle OpenMP threads sleep rather than spin, so
# that a threaded test does not take cores from the tests beside it.
# Unit tests: tests/unit/<module>/*_test.cpp, one executable per module linking only that
# module's library (so a test cannot lean on a layer above it), label "unit". Test names carry
# the module ("dem.ParallelBond.BreaksIn..."), so `ctest -R dem` selects one module.
file(GLOB unit_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(module_dir ${unit_modules})
  get_filename_component(module ${module_dir} NAME)
  file(GLOB module_sources CONFIGURE_DEPENDS ${module_dir}/*_test.cpp)
  if(module_sources)
    add_executable(unit_${module} ${module_sources})
    target_link_libraries(unit_${module} PRIVATE brisance_${module} GTest::gtest_main)
    target_compile_definitions(unit_${module} PRIVATE BRISANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_include_directories(unit_${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/, unit/<module>/ helpers
    gtest_discover_tests(unit_${module} TEST_PREFIX "${module}." PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1
                         ENVIRONMENT_MODIFICATION OMP_WAIT_POLICY=set:passive DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# Verification tests: tests/verification/<case>/*_test.cpp against closed forms, label "verification".
file(GLOB_RECURSE verification_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verification/*_test.cpp)
if(verification_sources)
  add_executable(verification_tests ${verification_sources})
  target_link_libraries(verification_tests PRIVATE brisance_app GTest::gtest_main)
  target_include_directories(verification_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(verification_tests PRIVATE BRISANCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(verification_tests PROPERTIES LABELS verification ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 120)
endif()

# End-to-end checks of the command line and its outputs (Python + meshio), label "unit"/"regression".
file(GLOB_RECURSE script_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.py)
foreach(script ${script_tests})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${script})
  string(REGEX MATCH "^[a-z]+" label ${rel})
  # py.<folder>.<script>: unique even when two cases name their scripts alike.
  get_filename_component(folder ${script} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  get_filename_component(stem ${script} NAME_WE)
  set(name ${folder}.${stem})
  add_test(NAME py.${name} COMMAND ${BRISANCE_PYTHON} ${script} $<TARGET_FILE:brisance>
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(py.${name} PROPERTIES LABELS ${label} TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
endforeach()

# The module layering: every #include "module/..." in src/ points down the module graph
# (tools/check_layering.py), so a cross-grain include fails here even where it would link.
add_test(NAME layout.layering COMMAND ${BRISANCE_PYTHON} ${PROJECT_SOURCE_DIR}/tools/check_layering.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.layering PROPERTIES LABELS unit)

# The code style: every C++ file formatted as .clang-format says (tools/check_format.sh; `make
# format` applies it).
find_program(BRISANCE_CLANG_FORMAT NAMES clang-format clang-format-14)
if(NOT BRISANCE_CLANG_FORMAT)
  set(BRISANCE_CLANG_FORMAT clang-format)
endif()
add_test(NAME layout.format COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh ${BRISANCE_CLANG_FORMAT})
set_tests_properties(layout.format PROPERTIES LABELS unit)
