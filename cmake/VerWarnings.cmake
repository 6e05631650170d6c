function(ver_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wno-sign-conversion)
  if(VER_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(ver_set_sanitizers target)
  if(VER_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${VER_SANITIZE} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=${VER_SANITIZE})
  endif()
endfunction()
