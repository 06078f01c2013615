# The project's modules: shared objects that a process loads with dlopen when it first needs them
# (tune/src/module_loader.h), so that one that does not use them does not pay for loading their
# libraries at start (the CMA-ES and MPI modules of fish::tune, the program's display module).

# fish_add_module(NAME SOURCE...): built into BUILD/lib/fishsim and installed into
# PREFIX/lib/fishsim (FISH_INSTALL), where ModuleCandidates looks first. Only the entry it marks
# visible is exported (hidden visibility; --exclude-libs keeps the static libraries it links
# inside). Every symbol is resolved at link time (-z defs), but under the sanitizers or the
# fuzzer's coverage, whose runtime the program that loads the module brings.
function(fish_add_module name)
  add_library(${name} MODULE ${ARGN})
  if(NOT FISH_SANITIZE AND NOT FISH_BUILD_FUZZ)
    target_link_options(${name} PRIVATE LINKER:-z,defs)
  endif()
  target_link_options(${name} PRIVATE LINKER:--exclude-libs,ALL)
  set_target_properties(${name} PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/fishsim)
  if(FISH_INSTALL)
    install(TARGETS ${name} LIBRARY DESTINATION lib/fishsim)
  endif()
endfunction()

# fish_module_paths(NAME PREFIX OUT): in OUT, the compile definitions PREFIX_BUILD_PATH (the build
# tree's file) and PREFIX_INSTALL_PATH (the configured installation's) that the loader of module
# NAME passes to ModuleCandidates.
function(fish_module_paths name prefix out)
  set(${out}
    "${prefix}_BUILD_PATH=\"$<TARGET_FILE:${name}>\""
    "${prefix}_INSTALL_PATH=\"${CMAKE_INSTALL_PREFIX}/lib/fishsim/$<TARGET_FILE_NAME:${name}>\""
    PARENT_SCOPE)
endfunction()
