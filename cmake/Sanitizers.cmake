# With STEADYMAP_SANITIZE=ON every target, including tests, links the ASan+UBSan runtimes.
if(STEADYMAP_SANITIZE)
  add_link_options(-fsanitize=address,undefined)
endif()
