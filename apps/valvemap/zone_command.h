// valvemap zone MODEL RUN... : the zone of confidence of a valve map (thesis Sec. 3.3, the zone acceptance).
//
//   valvemap zone model.json run.csv ... [--threshold 10] [--statistic mean|p95]
//                 [--axes dp,q | x,dp] [--grid NxM] [--min-count K] [--max-delay S]
//                 [--png zone.png] [-o zone.json] [--json] [--column ..] [--unit ..] [--strict]
//                 [--flow-from-displacement COLUMN ...] (valvemap/flow_source_options.h)
//
// Static recordings (held spool) build the %RSRE map and the zone; time-varying ones get the
// dynamic check (delay removed). The document (schema valvemap/zone/1) is described field by
// field in lib/zone/zone_document.h; its provenance options record the flags.
// Exit codes: 0 zone found; 1 empty zone ("empty zone: ..." on stderr; the document and the
// figure are still written, with "empty": true); 2 bad flag; 3 bad input.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "common/cli.h"
#include "common/ingest_options.h"
#include "valvemap/flow_source_options.h"
#include "zone/zone_options.h"

namespace valvemap {

struct ZoneCommandOptions {
  std::string model_path;
  std::vector<std::string> runs;
  double threshold_percent = kThesisRsreThresholdPercent;
  std::string statistic = "mean";
  std::string axes = "dp,q";
  std::string grid = std::to_string(ZoneOptions{}.grid_x) + "x" + std::to_string(ZoneOptions{}.grid_y);
  std::size_t min_count = ZoneOptions{}.min_count;
  double max_delay_s = ZoneOptions{}.max_delay_s;
  std::string png_path;  // heat map, written atomically when given
  cli::IngestOptions ingest;
  cli::FlowSourceOptions flow_source;
  cli::OutputOptions output;
};

int RunZone(const ZoneCommandOptions& options, std::ostream& out);

}  // namespace valvemap
