# SPDX-License-Identifier: GPL-3.0-or-later
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(brisance_fdem STATIC ${sources})
target_link_libraries(brisance_fdem PUBLIC brisance_mesh brisance_material brisance_explosive brisance_fracture brisance_contact brisance_gas
                      OpenMP::OpenMP_CXX)
