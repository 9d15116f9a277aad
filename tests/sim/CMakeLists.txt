# Simulator tests: physics validated against analytic cases, sensors, behaviours, the program
# interpreter, scenarios, protocols run from spec files, statistics on synthetic data with known answers,
# and determinism.
file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
iinv_add_test(sim_test SOURCES ${sim_test_sources} LIBS iinv_sim)
