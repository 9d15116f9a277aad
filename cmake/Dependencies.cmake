# Every dependency comes from Debian's packages (scripts/install-deps.sh installs them).
find_package(Boost 1.74 REQUIRED)               # Spirit X3 is header-only
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenSSL REQUIRED)              # SHA-256 digests that bind certificates to their specs
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GVC REQUIRED IMPORTED_TARGET libgvc)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)                # LP duals for the prover's price bound
if(IINV_BUILD_SIM)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
endif()
find_package(Threads REQUIRED)
if(IINV_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
endif()
if(IINV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
