# Scene 1: clumped ribbons (one rigid body each) fed into the mill; their first impacts.
# The clumped mill's spec needs none of the bonded scenes' common keys.
ribbonmill_spec_library(scene_clumped_mill_spec clumped_mill_spec.cpp)
ribbonmill_scene(clumped_mill SOURCES first_impact.cpp kinematic_first_impact.cpp)

ribbonmill_scene_benchmark(bench_clumped_mill bench_clumped_mill.cpp)
