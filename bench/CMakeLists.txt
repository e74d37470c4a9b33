# bench: benchmarks. bench/map_build.sh measures intermediate-map build time and peak RSS;
# offroad-bench (planning benchmarks) comes with the planning issues.
