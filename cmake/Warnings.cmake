# An INTERFACE target carrying the project's warning flags; VSEEDS_STRICT makes them errors.
add_library(vseeds_warnings INTERFACE)
target_compile_options(vseeds_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                       -Wno-missing-field-initializers
                       # GCC 12 reports false -Wrestrict overlaps inside std::string
                       # concatenation at -O2 and above (GCC bug 105651).
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(VSEEDS_STRICT)
  target_compile_options(vseeds_warnings INTERFACE -Werror)
endif()
