# Warnings are set per target, never globally, so third-party headers stay quiet.
function(hamstrip_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wpedantic>
    # GCC 12 reports a false -Wrestrict inside libstdc++'s std::string operator+ at -O2/-O3
    # (GCC bug 105329); it fires on every "text" + std::to_string(...) message.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()
