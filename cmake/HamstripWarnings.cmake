# Warnings are set per target, never globally, so third-party headers stay quiet.
function(hamstrip_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wpedantic>)
endfunction()
