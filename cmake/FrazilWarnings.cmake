# Warnings and sanitizers applied to every frazil target through frazil_options.
add_library(frazil_options INTERFACE)
target_compile_options(frazil_options INTERFACE -Wall -Wextra -Wpedantic)
if(FRAZIL_WERROR)
  target_compile_options(frazil_options INTERFACE -Werror)
endif()
if(FRAZIL_SANITIZE)
  target_compile_options(frazil_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(frazil_options INTERFACE -fsanitize=address,undefined)
endif()
