# Renderings for people (text), machines (JSON) and CI systems (SARIF); tables and lattices.
add_library(iinv_report STATIC style.cpp wrap.cpp output.cpp proof_text.cpp bound_text.cpp json_report.cpp
  machine_report.cpp sarif_report.cpp table.cpp lattice.cpp)
target_include_directories(iinv_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(iinv_report PRIVATE IINV_VERSION="${PROJECT_VERSION}")
target_link_libraries(iinv_report PUBLIC iinv_driver iinv_codec PRIVATE PkgConfig::GVC iinv_warnings)
