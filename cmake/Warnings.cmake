# Warnings as an INTERFACE target every project target links privately. Not -Wnull-dereference: at -O2
# GCC 12 reports it inside Bullet's inlined vector code (btVector3.h), which is not ours to change.
add_library(iinv_warnings INTERFACE)
target_compile_options(iinv_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wimplicit-fallthrough
  $<$<BOOL:${IINV_WARNINGS_AS_ERRORS}>:-Werror>)
# Results must repeat bit for bit across builds: no fused multiply-add contraction.
add_compile_options(-ffp-contract=off)
if(IINV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
