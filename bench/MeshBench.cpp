// Mesh generation against the memory bandwidth floor: writing the same number of bytes into a
// fresh buffer with memset, measured in the same run.
#include "core/Revolution.h"
#include "core/Shapes.h"
#include "core/Species.h"

#include <benchmark/benchmark.h>
#include <cstring>
#include <memory>

using namespace lightlab::core;

namespace {

RevolutionOptions options(const benchmark::State& state) {
    RevolutionOptions o;
    o.stacks = int(state.range(0));
    o.slices = int(state.range(1));
    o.normals = NormalMode::Smooth;  // indexed: shared vertices
    o.color = {0.95f, 0.75f, 0.3f};
    return o;
}

std::size_t meshBytes(const RevolutionOptions& o) {
    return revolutionVertexCount(o.stacks, o.slices, o.normals) * sizeof(Vertex) +
           3 * revolutionTriangleCount(o.stacks, o.slices) * sizeof(std::uint32_t);
}

void BM_MakeEllipsoid(benchmark::State& state) {
    const RevolutionOptions o = options(state);
    const Profile profile = ellipsoidProfile(1.3, 0.7);
    for (auto _ : state) {
        Mesh mesh = makeRevolution(profile, o);
        benchmark::DoNotOptimize(mesh.vertices.data());
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(meshBytes(o)));
    state.counters["MB"] = double(meshBytes(o)) / 1e6;
}
BENCHMARK(BM_MakeEllipsoid)->Args({1000, 1000})->Args({120, 60})->Unit(benchmark::kMillisecond);

// The universal egg (Narushin et al. eq. 5) through the same generator: its profile costs more per
// ring, but rings are few (stacks + 1) next to vertices, so it should cost about the ellipsoid's.
void BM_MakeUniversalEgg(benchmark::State& state) {
    RevolutionOptions o = options(state);
    o.spacing = Spacing::Cosine;
    const Profile profile = universalEggProfile(2.6, 1.9, 0.15, 1.4);
    for (auto _ : state) {
        Mesh mesh = makeRevolution(profile, o);
        benchmark::DoNotOptimize(mesh.vertices.data());
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(meshBytes(o)));
}
BENCHMARK(BM_MakeUniversalEgg)->Args({1000, 1000})->Args({96, 96})->Unit(benchmark::kMillisecond);

// A measured species' egg as --egg-species makes it: the name resolved in the table (without
// case) and Baker's profile built, then the same 96 x 96 mesh as BM_MakeUniversalEgg/96/96 (the
// table itself is parsed once, before the first iteration, as in a run of lightlab).
void BM_MakeSpeciesEgg(benchmark::State& state) {
    RevolutionOptions o = options(state);
    o.spacing = Spacing::Cosine;
    benchmark::DoNotOptimize(speciesTable().data());
    for (auto _ : state) {
        const Species* species = findSpecies("uria AALGE");
        const Profile profile = bakerProfile(2.6, species->t(), species->lambda());
        Mesh mesh = makeRevolution(profile, o);
        benchmark::DoNotOptimize(mesh.vertices.data());
        benchmark::DoNotOptimize(mesh.indices.data());
    }
}
BENCHMARK(BM_MakeSpeciesEgg)->Args({96, 96})->Unit(benchmark::kMillisecond);

// The same bytes as BM_MakeEllipsoid's mesh, memset into a fresh buffer each time (so both pay
// for the first touch of new pages).
void BM_MemsetMeshBytes(benchmark::State& state) {
    const std::size_t bytes = meshBytes(options(state));
    for (auto _ : state) {
        std::unique_ptr<char[]> buffer(new char[bytes]);
        std::memset(buffer.get(), 0x5a, bytes);
        benchmark::DoNotOptimize(buffer.get());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(bytes));
}
BENCHMARK(BM_MemsetMeshBytes)->Args({1000, 1000})->Args({120, 60})->Unit(benchmark::kMillisecond);

}  // namespace
