# steadymap_target_options(<target>): warnings (as errors) and sanitizers for the project's own targets
# only; third-party headers are included as SYSTEM through their imported targets.
function(steadymap_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  if(STEADYMAP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(STEADYMAP_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
