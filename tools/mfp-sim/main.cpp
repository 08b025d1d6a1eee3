// mfp-sim: runs a scenario end to end on the reference ground through the
// public C API and reports what mfp did (docs/DESIGN.md, "The simulator").
//
//   mfp-sim [SCENARIO.json] [--svg FILE] [--csv FILE] [--record FILE]
//           [--frames N] [--quiet] [--check]
//
// Without a scenario file it runs the built-in course. The step path is
// fixed point throughout; floating point here only formats and draws.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <string>

#include "course.h"
#include "csv.h"
#include "run.h"
#include "scenario_json.h"
#include "summary.h"
#include "svg/svg.h"

namespace {

int usage() {
  fprintf(stderr,
          "usage: mfp-sim [SCENARIO.json] [--svg FILE] [--csv FILE] [--record FILE] [--frames N] [--quiet] [--check]\n"
          "  no scenario: the built-in course\n"
          "  --svg FILE     a picture: side view (terrain, FK and placed foot paths, contacts, plants, pelvis,\n"
          "                 backs turned by align_body)\n"
          "                 and top view (footprints)\n"
          "  --csv FILE     a per-frame trace\n"
          "  --record FILE  a golden trace (tools/trace/TRACE_FORMAT.md)\n"
          "  --frames N     stop after N frames\n"
          "  --quiet        print nothing but errors and --check's verdict\n"
          "  --check        exit 1 unless every segment is within its bounds (sole, pop, stretch, skate, body;\n"
          "                 SCENARIO_FORMAT.md, \"bounds\") and gaps fall back to FK\n");
  return 2;
}

}  // namespace

int main(int argc, char **argv) {
  const char *scenario_path = nullptr, *svg = nullptr, *csv = nullptr;
  sim::RunOptions options;
  bool quiet = false, check = false;
  for (int i = 1; i < argc; ++i) {
    const char *a = argv[i];
    const bool has_value = i + 1 < argc;
    if (!strcmp(a, "--svg") && has_value) svg = argv[++i];
    else if (!strcmp(a, "--csv") && has_value) csv = argv[++i];
    else if (!strcmp(a, "--record") && has_value) options.record_path = argv[++i];
    else if (!strcmp(a, "--frames") && has_value) {
      char *end = nullptr;
      long n = strtol(argv[++i], &end, 10);
      if (!end || *end || n < 0 || n > 100000000) return fprintf(stderr, "mfp-sim: --frames wants a count\n"), 2;
      options.frames = (int32_t)n;
    } else if (!strcmp(a, "--quiet")) quiet = true;
    else if (!strcmp(a, "--check")) check = true;
    else if (a[0] != '-' && !scenario_path) scenario_path = a;
    else return usage();
  }

  sim::Scenario scenario;
  std::string error;
  if (scenario_path) {
    if (!sim::load_scenario_file(scenario_path, &scenario, &error)) {
      fprintf(stderr, "mfp-sim: %s: %s\n", scenario_path, error.c_str());
      return 1;
    }
  } else {
    scenario = sim::builtin_course();
  }
  // The scenario's own outputs, where the command line names none.
  if (!svg && !scenario.outputs.svg.empty()) svg = scenario.outputs.svg.c_str();
  if (!csv && !scenario.outputs.csv.empty()) csv = scenario.outputs.csv.c_str();
  if (!options.record_path && !scenario.outputs.record.empty()) options.record_path = scenario.outputs.record.c_str();
  options.progress = !quiet && isatty(2);

  sim::RunRecord record;
  if (!sim::run_scenario(scenario, options, &record, &error)) {
    fprintf(stderr, "mfp-sim: %s\n", error.c_str());
    return 1;
  }
  const std::vector<sim::SegmentSummary> rows = sim::summarize(scenario, record);
  if (!quiet) sim::print_summary(stdout, scenario, record, rows);
  if (svg && !sim::write_svg(scenario, record, svg, &error)) return fprintf(stderr, "mfp-sim: %s\n", error.c_str()), 1;
  if (csv && !sim::write_csv(scenario, record, csv, &error)) return fprintf(stderr, "mfp-sim: %s\n", error.c_str()), 1;
  if (!quiet) {
    if (svg) printf("picture: %s\n", svg);
    if (csv) printf("per-frame trace: %s\n", csv);
    if (options.record_path) printf("golden trace: %s\n", options.record_path);
  }
  if (check && !sim::check_bounds(stdout, rows)) return 1;
  return 0;
}
