# Applies VSEEDS_SANITIZE (e.g. "address;undefined" or "thread") to every target in the build.
if(VSEEDS_SANITIZE)
  list(JOIN VSEEDS_SANITIZE "," _vseeds_san)
  add_compile_options(-fsanitize=${_vseeds_san} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${_vseeds_san})
  if("undefined" IN_LIST VSEEDS_SANITIZE)
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
