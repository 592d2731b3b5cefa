# SPDX-License-Identifier: BSD-3-Clause
# Compile options shared by every target of our own code.
if(QUATVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors on our code only; third-party headers come in as SYSTEM
# include directories through their imported targets.
function(quatview_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
    # GCC 12 reports maybe-uninitialized inside OpenMesh's property templates
    # once they are inlined into our code (a known false positive there).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>
    # __FILE__ (VTK's warning macros name it) relative to the tree: the
    # package names no build machine's path, and builds are reproducible.
    -fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)
  target_compile_definitions(${target} PRIVATE QUATVIEW_VERSION="${PROJECT_VERSION}"
    # Debian's hardening: checked string and memory calls where the size is
    # known (glibc wants optimisation for it: the optimised build types only).
    $<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>,$<CONFIG:MinSizeRel>>:_FORTIFY_SOURCE=2>)
  target_compile_options(${target} PRIVATE -fstack-protector-strong)
  # Read-only relocations, bound at start (lintian's hardening-no-bindnow).
  target_link_options(${target} PRIVATE -Wl,-z,relro -Wl,-z,now)
endfunction()
