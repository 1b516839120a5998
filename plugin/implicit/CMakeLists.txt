# The implicit integrator (docs/implicit.md).
#
# sinter_implicit_core: the pure C++ parts (conjugate gradient, contact
# network operator, preconditioners, step control, options), header-only and
# unit-tested without LIGGGHTS (tests/implicit).
add_library(sinter_implicit_core INTERFACE)
target_include_directories(sinter_implicit_core INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sinter_implicit_core INTERFACE sinter_core)

# The LIGGGHTS side goes into the plugin library itself: the fix and the hook
# through which the sintering normal model creates it
# (liggghts/normal_model_sintering.h includes sintering_implicit_hook.h when
# it is on the include path).
target_sources(liggghts_sinter PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}/fix_sinter_implicit.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/sintering_implicit_hook.cpp")
target_include_directories(liggghts_sinter PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
