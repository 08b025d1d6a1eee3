// The benchmarks' main: Google Benchmark's usual console output (only the aggregates when
// repeated), then each fixed-point figure over its float-oracle twin from the same run (BM_x over
// BM_float_x, the fastest repetition of each), the ratio the targets are stated in (README:
// Performance).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

class RatioReporter : public benchmark::ConsoleReporter {
public:
    RatioReporter() : ConsoleReporter(OO_Tabular) {}  // no colour codes in logs
    // Keeps each benchmark's fastest repetition for the ratios: on a shared machine the slow ones
    // are other jobs' time. With repetitions, only the aggregates are printed.
    void ReportRuns(const std::vector<Run> &runs) override {
        std::vector<Run> shown;
        for (const Run &run : runs) {
            if (run.run_type == Run::RT_Iteration && !run.error_occurred) {
                const double ns = run.GetAdjustedCPUTime() * (run.time_unit == benchmark::kMicrosecond ? 1e3 : 1);
                const auto known = fastest_ns_.find(run.benchmark_name());
                if (known == fastest_ns_.end() || ns < known->second) fastest_ns_[run.benchmark_name()] = ns;
                repetitions_ = run.repetitions > repetitions_ ? run.repetitions : repetitions_;
            }
            if (run.run_type == Run::RT_Aggregate || run.repetitions <= 1) shown.push_back(run);
        }
        if (!shown.empty()) ConsoleReporter::ReportRuns(shown);
    }
    void PrintRatios() const {
        bool header = false;
        for (const auto &entry : fastest_ns_) {
            const std::string &name = entry.first;
            if (name.rfind("BM_float_", 0) == 0) continue;
            const auto twin = fastest_ns_.find("BM_float_" + name.substr(3));
            if (twin == fastest_ns_.end()) continue;
            if (!header) {
                std::printf("\nfixed point / float oracle (CPU time, the fastest of %lld repetition(s) each):\n",
                            (long long)repetitions_);
                header = true;
            }
            std::printf("  %-28s %9.1f ns / %9.1f ns = %.2f\n", name.c_str() + 3, entry.second, twin->second,
                        entry.second / twin->second);
        }
    }

private:
    std::map<std::string, double> fastest_ns_;
    int64_t repetitions_ = 1;
};

}  // namespace

int main(int argc, char **argv) {
    benchmark::Initialize(&argc, argv);
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.PrintRatios();
    benchmark::Shutdown();
    return 0;
}
