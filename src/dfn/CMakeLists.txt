# SPDX-License-Identifier: GPL-3.0-or-later
# Discrete fracture network: joint sets and their traces, shared by the dem and fdem engines.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(brisance_dfn STATIC ${sources})
target_link_libraries(brisance_dfn PUBLIC brisance_core brisance_options)
