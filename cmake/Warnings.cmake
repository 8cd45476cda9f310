# survplan_warnings: the project's warning set (and sanitizers when asked), linked privately by every target.
add_library(survplan_warnings INTERFACE)
target_compile_options(survplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(SURVPLAN_WERROR)
  target_compile_options(survplan_warnings INTERFACE -Werror)
endif()
if(SURVPLAN_SANITIZE)
  target_compile_options(survplan_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_link_options(survplan_warnings INTERFACE -fsanitize=address,undefined)
endif()
