# iinv_plot: a thin PLplot wrapper (SVG and PNG) shared by the MEMS tools and the simulator.
add_library(iinv_plot STATIC series_builders.cpp figure_writer.cpp)
target_include_directories(iinv_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(iinv_plot PRIVATE PkgConfig::PLPLOT iinv_warnings)
