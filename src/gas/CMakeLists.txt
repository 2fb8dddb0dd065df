# SPDX-License-Identifier: GPL-3.0-or-later
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(brisance_gas STATIC ${sources})
target_link_libraries(brisance_gas PUBLIC brisance_core PRIVATE Eigen3::Eigen)
