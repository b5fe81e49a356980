# apfm_set_warnings(<target>): the project's one place for compiler warnings.
function(apfm_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(APFM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
