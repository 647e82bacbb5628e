// The regression manifest (`valvemap regress`, the closed-loop and regression acceptance): a TOML file of cases, each
// what a user would run on the command line (an ordered list of tool invocations in a fresh work directory) followed by
// checks of the figures the steps wrote, each with its expected value and tolerance.
//
//   [[case]]
//   name = "fit"                          # unique; letters, digits, '-', '_', '.'
//   description = "..."                   # optional
//   timeout_s = 120                       # optional: each step is killed after this [s]
//   pipeline = "pipeline.toml"            # optional: that description's steps run first
//   steps = [                             # run in order in the case's work directory
//     ["valvemap", "fit", "{data}/sim-static/*.csv", "--branch", "positive", "-o", "model.json"],
//     ["valvesim", "lffc", "--json", ">", "lffc.json"],     # "> FILE" last: stdout to FILE
//   ]
//     [[case.check]]
//     figure = "C4"                       # the name in the table and in failure messages
//     document = "model.json"             # a file the steps wrote, relative to the work directory
//     pointer = "/coefficients/C4"        # JSON pointer (RFC 6901) to the measured value; a
//                                         # segment [name=X] picks the array element named X
//     unit = "m^2/(s Pa^0.5)"             # printed beside every number of the check
//     expected = 9.5716e-05               # what --update rewrites
//     sigma = "/stderr/C4"                # exactly one tolerance key, see ToleranceKind
//     k = 3
//
// Steps: the first word is a tool (valvemap, sysid or valvesim), found in the tools directory.
// Placeholders {data} (the data directory: the manifest's own, or --data) and {work} (the case's
// work directory); an argument with * ? or [ is a glob, expanded in sorted (byte) order. Every
// step's stderr goes to step<i>.stderr (i from 1), its stdout to step<i>.stdout unless "> FILE".
//
// Named values: a top-level `values = "pipeline.toml"` takes the [values] of that pipeline
// description (see Pipeline), so a case writes "m={spool_mass_kg}" where the description holds
// the number once; they are replaced when the manifest is read. Any other {name} is an error.
//
// Templates ([[template]], see Template below) give one case per match of a glob.
//
// Errors are bad input (exit 3) with the place in the manifest, e.g.
//   data/regress.toml:12:3: unknown key "expectd" in a check (expected one of: figure, ...)
//   data/regress.toml:4:13: expected a tool (valvemap, sysid or valvesim), got "rm"
//   data/regress.toml:9:1: expected exactly one tolerance key (sigma, rel, abs, max, min,
//     poles_rel, iou_min, sha256_from) in check "C4", found none
// Lines and columns are 1-based; columns count UTF-8 characters (toml++ source regions).
#pragma once

#include <complex>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"

namespace valvemap::regress {

// A place in the manifest text: 1-based line, 1-based column in UTF-8 characters.
struct SourcePosition {
  long line = 0;
  long column = 0;
};

// [begin, end) of a value in the manifest text (what --update replaces).
struct SourceRange {
  SourcePosition begin;
  SourcePosition end;
};

// How a measured figure is compared with its expected value (the TOML key that selects it):
enum class ToleranceKind {
  kSigma,     // sigma = "/pointer/to/stderr", k = 3: |measured - expected| <= k * stderr, the
              // standard error read from the same document (coefficient drift)
  kRelative,  // rel = 0.02: |measured - expected| <= rel * |expected|
  kAbsolute,  // abs = 0.5: |measured - expected| <= abs, in the check's unit
  kMax,       // max = 5: measured <= max (an upper bound, e.g. %RSRE); expected is the baseline
  kMin,       // min = 95: measured >= min (a lower bound, e.g. fit %); expected is the baseline
  kPoles,     // poles_rel = 0.02: the measured poles ([[re, im], ...], rad/s) matched to the
              // expected ones in order of magnitude, each within poles_rel * |expected pole|
  kZoneIou,   // iou_min = 0.9: intersection over union of the measured zone polygons with the
              // expected zone (expected = a valvemap/zone/1 file relative to the manifest)
  kSha256,    // sha256_from = "#ifndef": SHA-256 of the document from its first line starting
              // with that text (a banner with paths, dates and input hashes is left out)
  kLimits,    // a template's acceptance limits: min = a and/or max = b, a <= measured <= b;
              // no expected value (an acceptance test, not a regression; --update leaves it)
};
std::string ToString(ToleranceKind kind);  // the TOML key: "sigma", "rel", ...; "limits"
Expected<ToleranceKind> ToleranceKindFromString(std::string_view key);

struct Check {
  std::string figure;
  std::string document;  // relative to the case's work directory
  std::string pointer;   // JSON pointer; empty for kSha256
  std::string unit;      // unit of the figure as printed ("1" for a pure number); not given
                         // for poles (rad/s), iou_min and sha256_from
  ToleranceKind kind = ToleranceKind::kRelative;
  double tolerance = 0.0;     // k, rel, abs, max, min, poles_rel or iou_min (unused: sha256)
  std::string sigma_pointer;  // kSigma: pointer to the standard error in the same document
  std::string digest_from;    // kSha256
  // The expected value: a number (kSigma .. kMin), poles (kPoles), the expected zone's file
  // (kZoneIou) or a lower-case hex digest (kSha256).
  double expected = 0.0;
  std::optional<double> minimum, maximum;  // kLimits, in `unit`; at least one is set
  std::vector<std::complex<double>> expected_poles;
  std::string expected_text;
  SourceRange expected_range;  // where the expected value is written
  SourcePosition position;     // the check's first key, for messages
};

struct Step {
  std::vector<std::string> args;  // args[0] is the tool; {data}, {work} (and a template's {name},
                                  // {path}) not yet substituted, named values already
  std::string stdout_file;        // from "> FILE"; empty: step<i>.stdout
  SourcePosition position;
};

// The wall-clock limit of each step unless a case sets timeout_s: ten times the slowest bundled
// step (`valvesim lffc` with its pipeline, ~8 s), so only a hung tool reaches it.
inline constexpr double kDefaultStepTimeout_s = 120.0;

struct Case {
  std::string name;
  std::string description;
  double step_timeout_s = kDefaultStepTimeout_s;  // timeout_s: each step is killed after this [s]
  std::vector<Step> steps;
  std::vector<Check> checks;
  SourcePosition position;
};

// A [[template]]: one case per match of a glob, for a lot of items alike (a fleet of valves,
// docs/fleet.md). Keys as a case's, plus
//   for_each = "{data}/valves/*/"   # a glob: a trailing '/' matches folders, else files
//   name = "{name}"                 # optional, the default: the case's name
// and checks that are acceptance limits (`min` and/or `max`, no `expected`). In the name, the
// description, the steps and the checks' documents and pointers, {name} is the match's folder
// name (a file's name without its extension) and {path} the match as globbed (a folder with
// its trailing '/'). Expanded by ExpandTemplates (manifest_template.h).
struct Template {
  Case pattern;          // name, steps and checks with {name} and {path} unexpanded
  std::string for_each;  // with {data} unexpanded
  SourcePosition position;
};

struct Manifest {
  std::string path;                 // as given (for messages)
  std::string directory;            // the manifest's directory (absolute): default {data}, expected files
  std::string text;                 // the manifest as read (for --update)
  std::vector<Case> cases;          // the [[case]]s, then (once expanded) the templates' cases
  std::vector<Template> templates;  // in manifest order
};

// The tools a step may run.
inline constexpr const char* kManifestTools[] = {"valvemap", "sysid", "valvesim"};

// Named values of a pipeline description, name -> the text that replaces {name} in a step.
using NamedValues = std::map<std::string, std::string>;

// A pipeline description (data/pipeline.toml, run by `valvemap pipeline`, by valvesim's
// no-argument mode and, through a case's `pipeline` key, by regression cases): the steps of a
// case without checks, in the same words.
//   description = "..."                   # optional
//   timeout_s = 120                       # optional: each step is killed after this [s]
//   values.spool_mass_kg = 0.2174         # optional: named values (a [values] table), each a
//                                         # number or a string; {spool_mass_kg} in a step is
//                                         # replaced by it (a number by the shortest text that
//                                         # reads back as it). Names: letters, digits, '_',
//                                         # other than data, work, name and path.
//   steps = [["valvemap", "fit", "{data}/sim-static/*.csv", "-o", "model.json"], ...]
// Errors are bad input with the place in the description, as for a manifest, e.g.
//   data/pipeline.toml:53:13: unknown placeholder "{spool_mass}" (expected {data}, {work},
//     {corner_supply_range_Pa}, {spool_mass_kg} or {spring_rate_N_per_m})
struct Pipeline {
  std::string path;  // as given (for messages)
  std::string description;
  double step_timeout_s = kDefaultStepTimeout_s;
  NamedValues values;       // [values], as substituted into `steps`
  std::vector<Step> steps;  // with the values substituted; {data} and {work} not yet
};
Expected<Pipeline> ParsePipeline(std::string_view text, const std::string& path);
Expected<Pipeline> ReadPipeline(const std::string& path);  // "cannot open PATH: reason" when unreadable

// True for a valid case name (letters, digits, '-', '_', '.', not starting with '.'), and the
// message for one that is not.
bool IsCaseName(const std::string& name);
std::string CaseNameExpected(const std::string& name);

// Parses manifest `text`; `path` names it in messages and gives the manifest's directory.
Expected<Manifest> ParseManifest(std::string_view text, const std::string& path);

// Reads and parses the manifest at `path` ("cannot open PATH: reason" when unreadable).
Expected<Manifest> ReadManifest(const std::string& path);

}  // namespace valvemap::regress
