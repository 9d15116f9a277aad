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

# mimalloc under the executables (iinv, the benchmarks): a check makes many small allocations per claim, and
# with mimalloc instead of glibc's malloc `iinv check` spent 14 % less CPU on the bundled specs' shape and 26 %
# less on the issue-sized wide spec (docs/calculus.md, "Wide specs"). Not under the sanitizers or libFuzzer,
# which replace malloc themselves. Without the package the build goes on with glibc's malloc.
option(IINV_WITH_MIMALLOC "Link the executables with mimalloc (Debian: libmimalloc-dev)" ON)
if(IINV_WITH_MIMALLOC AND NOT IINV_SANITIZE AND NOT IINV_BUILD_FUZZ)
  find_package(mimalloc 2.0 QUIET)
  if(NOT mimalloc_FOUND)
    message(STATUS "mimalloc not found: the executables use glibc's malloc")
  endif()
endif()
# Links mimalloc into an executable so that it replaces malloc for the whole process (a shared library ahead of
# libc; --no-as-needed because nothing calls it by name).
function(iinv_use_mimalloc target)
  if(TARGET mimalloc AND IINV_WITH_MIMALLOC AND NOT IINV_SANITIZE AND NOT IINV_BUILD_FUZZ)
    target_link_libraries(${target} PRIVATE -Wl,--push-state,--no-as-needed mimalloc -Wl,--pop-state)
  endif()
endfunction()
