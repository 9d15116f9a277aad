# The modules and what each may use: the only modules whose headers its sources may include (`#include
# "MODULE/..."`) and whose libraries it may link. Dependencies point one way, from the front of this list
# (the command line) to its back (the calculus); a change that needs another edge adds it here, on purpose.
#
# Included by the top-level CMakeLists (configure fails on a forbidden include, naming the file and line),
# and runnable alone, which the test suite does on a fixture that breaks the rules:
#   cmake -DIINV_BOUNDARIES_ROOT=DIR -P cmake/ModuleBoundaries.cmake
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.25)  # IN_LIST and continue(), as in the project
endif()

set(iinv_module_folders
  cli=src/cli design=src/design lsp=src/lsp sim=sim report=src/report driver=src/driver lint=src/lint
  frontend=src/frontend index=src/index format=src/format elab=src/elab scenario=src/scenario grammar=grammar ast=src/ast
  mems=src/mems plot=src/plot prover=src/prover codec=src/codec kernel=src/kernel calculus=src/calculus
  diag=src/diag)
set(iinv_may_use_cli codec design diag driver elab format kernel lsp mems plot prover report scenario sim)
set(iinv_may_use_design calculus codec driver elab kernel plot prover report)
set(iinv_may_use_lsp calculus driver elab format frontend grammar index prover report)
set(iinv_may_use_sim calculus diag elab frontend plot scenario)
set(iinv_may_use_report calculus codec driver frontend prover)
set(iinv_may_use_driver calculus codec diag elab frontend lint prover scenario)
set(iinv_may_use_frontend ast diag elab grammar index lint)
set(iinv_may_use_lint calculus diag elab index)
set(iinv_may_use_index ast)
set(iinv_may_use_format ast diag grammar)
set(iinv_may_use_elab ast calculus diag grammar mems scenario)
set(iinv_may_use_scenario ast diag)
set(iinv_may_use_grammar ast diag)
set(iinv_may_use_ast calculus diag)
set(iinv_may_use_mems)
set(iinv_may_use_plot)
set(iinv_may_use_prover calculus kernel)
set(iinv_may_use_codec calculus kernel)
set(iinv_may_use_kernel calculus)
set(iinv_may_use_calculus)
set(iinv_may_use_diag)

set(iinv_modules)
foreach(entry ${iinv_module_folders})
  string(REGEX REPLACE "=.*$" "" module ${entry})
  list(APPEND iinv_modules ${module})
endforeach()

# Fails (FATAL_ERROR) at the first source file of a module that includes a header of a module it may not use.
# A folder that is no module of ours (a library's own layout, such as "nlohmann/json.hpp") is not checked.
function(iinv_check_module_includes root)
  foreach(entry ${iinv_module_folders})
    string(REPLACE "=" ";" pair ${entry})
    list(GET pair 0 module)
    list(GET pair 1 folder)
    if(NOT IS_DIRECTORY ${root}/${folder})
      continue()
    endif()
    file(GLOB_RECURSE sources RELATIVE ${root} ${root}/${folder}/*.cpp ${root}/${folder}/*.hpp)
    foreach(source ${sources})
      file(STRINGS ${root}/${source} includes REGEX "^[ \t]*#[ \t]*include[ \t]*\"[a-z_]+/")
      foreach(line ${includes})
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([a-z_]+)/.*$" "\\1" used "${line}")
        if(used STREQUAL module OR NOT used IN_LIST iinv_modules OR used IN_LIST iinv_may_use_${module})
          continue()
        endif()
        string(STRIP "${line}" line)
        message(FATAL_ERROR "${source}: '${line}': module '${module}' may not use module '${used}' "
                            "(it may use: ${iinv_may_use_${module}}). If the dependency is meant, add it to "
                            "iinv_may_use_${module} in cmake/ModuleBoundaries.cmake; if not, move the code.")
      endforeach()
    endforeach()
  endforeach()
endfunction()

# Fails when a module's library links another module's library it may not use (after the targets exist).
function(iinv_check_module_links)
  foreach(entry ${iinv_module_folders})
    string(REPLACE "=" ";" pair ${entry})
    list(GET pair 0 module)
    if(NOT TARGET iinv_${module})
      continue()
    endif()
    get_target_property(direct iinv_${module} LINK_LIBRARIES)
    get_target_property(interface iinv_${module} INTERFACE_LINK_LIBRARIES)
    foreach(lib ${direct} ${interface})
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
      if(NOT lib MATCHES "^iinv_([a-z_]+)$")
        continue()
      endif()
      set(used ${CMAKE_MATCH_1})
      if(used STREQUAL module OR NOT used IN_LIST iinv_modules)
        continue()  # iinv_warnings and other helpers are no modules
      endif()
      if(NOT used IN_LIST iinv_may_use_${module})
        message(FATAL_ERROR "target iinv_${module} links iinv_${used}: module '${module}' may not use "
                            "'${used}' (cmake/ModuleBoundaries.cmake)")
      endif()
    endforeach()
  endforeach()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND IINV_BOUNDARIES_ROOT)
  iinv_check_module_includes(${IINV_BOUNDARIES_ROOT})
endif()
