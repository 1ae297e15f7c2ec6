// The catalogue's cost: one message looked up in Polish (what every label of the panel costs each
// frame it is drawn), and the panel's equation text in English and in Polish (words looked up,
// numbers formatted as before).
#include "core/Presentation.h"
#include "core/SceneState.h"
#include "core/Translate.h"

#include <benchmark/benchmark.h>

using namespace lightlab;

namespace {

void BM_TranslateMessage(benchmark::State& state) {
    core::setLanguage("pl");
    for (auto _ : state) benchmark::DoNotOptimize(core::fill(core::tr("must be %s"), {"a number"}));
    core::setLanguage("en");
}

void equation(benchmark::State& state, const char* language) {
    core::setLanguage(language);
    core::SceneState s;
    s.specular = 0.8f;
    for (auto _ : state) benchmark::DoNotOptimize(core::equationText(s));
    core::setLanguage("en");
}
void BM_EquationTextEnglish(benchmark::State& state) { equation(state, "en"); }
void BM_EquationTextPolish(benchmark::State& state) { equation(state, "pl"); }

}  // namespace

BENCHMARK(BM_TranslateMessage);
BENCHMARK(BM_EquationTextEnglish);
BENCHMARK(BM_EquationTextPolish);
