# SPDX-License-Identifier: GPL-3.0-or-later
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(brisance_mesh STATIC ${sources})
target_link_libraries(brisance_mesh PUBLIC brisance_core OpenMP::OpenMP_CXX PRIVATE Gmsh::Gmsh)
