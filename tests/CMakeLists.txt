find_package(GTest REQUIRED)
include(GoogleTest)
# One GoogleTest program a `test` row of cmake/layers.txt (tests/<layer>/*.cpp), linking its layer, the layers it
# includes and the reference it checks against, nothing else.
rcbf_add_layer_tests()
if(TARGET test_apps)
  add_dependencies(test_apps rcbf_cli)
endif()

