// The benchmarks' main: Google Benchmark's usual console output, then each fixed-point figure over
// its float-oracle twin from the same run (BM_x over BM_float_x), the ratio the targets are
// stated in (README: Performance).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace {

class RatioReporter : public benchmark::ConsoleReporter {
public:
    RatioReporter() : ConsoleReporter(OO_Tabular) {}  // no colour codes in logs
    void ReportRuns(const std::vector<Run> &runs) override {
        for (const Run &run : runs)
            if (run.run_type == Run::RT_Iteration && !run.error_occurred)
                cpu_ns_[run.benchmark_name()] = run.GetAdjustedCPUTime() * (run.time_unit == benchmark::kMicrosecond ? 1e3 : 1);
        ConsoleReporter::ReportRuns(runs);
    }
    void PrintRatios() const {
        bool header = false;
        for (const auto &entry : cpu_ns_) {
            const std::string &name = entry.first;
            if (name.rfind("BM_float_", 0) == 0) continue;
            const auto twin = cpu_ns_.find("BM_float_" + name.substr(3));
            if (twin == cpu_ns_.end()) continue;
            if (!header) std::printf("\nfixed point / float oracle (CPU time, same run):\n"), header = true;
            std::printf("  %-28s %9.1f ns / %9.1f ns = %.2f\n", name.c_str() + 3, entry.second, twin->second,
                        entry.second / twin->second);
        }
    }

private:
    std::map<std::string, double> cpu_ns_;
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
