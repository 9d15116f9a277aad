# libFuzzer targets (clang only, IINV_BUILD_FUZZ=ON): the parser, and `verify`, which reads untrusted JSON.
# Each target compiles the libraries it exercises from their sources, so that the sanitizers and the
# coverage instrumentation reach the code under test, not only the entry point.
if(NOT IINV_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "IINV_BUILD_FUZZ needs clang (CXX=clang++); the fuzz targets are not built")
  return()
endif()

# Absolute source paths of library targets.
function(iinv_sources_of out)
  set(all)
  foreach(target ${ARGN})
    get_target_property(sources ${target} SOURCES)
    get_target_property(dir ${target} SOURCE_DIR)
    foreach(s ${sources})
      if(IS_ABSOLUTE ${s})
        list(APPEND all ${s})
      else()
        list(APPEND all ${dir}/${s})
      endif()
    endforeach()
  endforeach()
  set(${out} ${all} PARENT_SCOPE)
endfunction()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g1 -O1)

# `fuzzers` builds every target below and nothing else of the tree (scripts/test.sh's fuzz stage).
add_custom_target(fuzzers)

function(iinv_add_fuzz name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBRARIES;LIBS" ${ARGN})
  iinv_sources_of(library_sources ${F_LIBRARIES})
  add_executable(${name} ${F_SOURCES} ${library_sources})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_link_libraries(${name} PRIVATE ${F_LIBS} iinv_warnings)
  add_dependencies(fuzzers ${name})
endfunction()

iinv_add_fuzz(parse_fuzz SOURCES parse_fuzz.cpp LIBRARIES iinv_grammar iinv_diag iinv_format LIBS fmt::fmt Boost::headers)
iinv_add_fuzz(verify_fuzz SOURCES verify_fuzz.cpp LIBRARIES iinv_codec iinv_kernel iinv_calculus
  LIBS fmt::fmt nlohmann_json::nlohmann_json OpenSSL::Crypto)
# The language server's sessions: its own sources instrumented, the front end and prover linked as built.
iinv_add_fuzz(lsp_message_fuzz SOURCES lsp_message_fuzz.cpp LIBRARIES iinv_lsp iinv_index LIBS iinv_report iinv_format nlohmann_json::nlohmann_json
  Threads::Threads)
