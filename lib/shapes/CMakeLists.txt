# hamstrip::shapes: closed quad meshes made by hamstrip itself (torus, cube, Klein bottle, genus-g
# surfaces) and one level of Catmull-Clark refinement, for the tests, `hamstrip gen` and the
# benchmark. Its header is <hamstrip/shapes.h> (lib/include, not installed); it is not installed
# either, so the installed hamstrip::core holds only the algorithms.
add_library(hamstrip_shapes STATIC shapes.cpp)
add_library(hamstrip::shapes ALIAS hamstrip_shapes)
target_link_libraries(hamstrip_shapes PUBLIC hamstrip::core)
hamstrip_warnings(hamstrip_shapes)
