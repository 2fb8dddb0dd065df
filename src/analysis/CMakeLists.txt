# SPDX-License-Identifier: GPL-3.0-or-later
# brisance_analysis_core: the measures that know neither engine (size distributions, blast
# geometry and metrics on plain arrays), below both engines so that each engine's adapter, dem's
# included, shares one implementation. brisance_analysis: the rest, on the FDEM solver's state.
set(engine_neutral_sources size_distribution.cpp blast_geometry.cpp blast_metrics.cpp muckpile.cpp)
list(TRANSFORM engine_neutral_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(brisance_analysis_core STATIC ${engine_neutral_sources})
target_link_libraries(brisance_analysis_core PUBLIC brisance_core)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM sources ${engine_neutral_sources})
add_library(brisance_analysis STATIC ${sources})
target_link_libraries(brisance_analysis PUBLIC brisance_fdem brisance_analysis_core)
