find_package(benchmark REQUIRED)
add_executable(lightlab_bench MeshBench.cpp RenderBench.cpp ExportBench.cpp WindowBench.cpp AnimationBench.cpp CheckBench.cpp
               TranslateBench.cpp)
target_link_libraries(lightlab_bench PRIVATE lightlab_app benchmark::benchmark benchmark::benchmark_main)
