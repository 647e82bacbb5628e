#include "log/signal_table.h"

#include <cmath>
#include <map>
#include <optional>

#include "base/number_text.h"
#include "log/text.h"

namespace valvemap {
namespace {

std::string VariablePrefix(const std::string& source, const std::string& variable) {
  return source + ": variable '" + variable + "'";
}

}  // namespace

std::string ShapeText(const std::vector<std::size_t>& dims) {
  std::string shape;
  for (const std::size_t d : dims) {
    if (!shape.empty()) shape.push_back('x');
    shape.append(std::to_string(d));
  }
  return shape;
}

std::string DescribeNumeric(const std::vector<std::size_t>& dims, bool complex) {
  const std::string kind = complex ? "complex" : "real";
  std::size_t count = 1, long_dimensions = 0;
  for (const std::size_t d : dims) {
    count *= d;
    if (d != 1) ++long_dimensions;
  }
  const std::string shape = ShapeText(dims);
  if (count > 0 && long_dimensions <= 1) {
    return "a " + kind + " vector of " + std::to_string(count) + " value" + (count == 1 ? "" : "s");
  }
  return "a " + shape + " " + kind + (dims.size() > 2 ? " array" : " matrix");
}

Expected<SignalTable> TableFromCandidates(const std::string& source, std::vector<SignalCandidate> candidates,
                                          std::vector<NamedText> texts, const std::vector<std::string>& found) {
  if (candidates.empty()) {
    std::string list;
    for (const std::string& item : found) list += list.empty() ? item : ", " + item;
    return BadInput(source + ": no numeric variables (found: " + (list.empty() ? "nothing" : list) + ")");
  }
  // The length most real vectors share: the odd one out is the one reported.
  std::map<std::size_t, std::size_t> votes;
  std::optional<std::size_t> length;
  for (const SignalCandidate& candidate : candidates) {
    if (!candidate.got.empty()) continue;
    const std::size_t n = candidate.signal.values.size();
    const std::size_t count = ++votes[n];
    if (!length || count > votes[*length]) length = n;
  }
  SignalTable table;
  for (SignalCandidate& candidate : candidates) {
    const std::string got =
        candidate.got.empty() ? DescribeNumeric({candidate.signal.values.size()}, false) : candidate.got;
    if (!candidate.got.empty() || candidate.signal.values.size() != *length) {
      return BadInput(VariablePrefix(source, candidate.signal.variable) + ": expected a real " +
                      (length ? "vector of " + std::to_string(*length) + " values" : "vector") + ", got " + got);
    }
    table.signals.push_back(std::move(candidate.signal));
  }
  table.texts = std::move(texts);
  return table;
}

Expected<Recording> RecordingFromSignals(const std::string& source, SignalTable table, const ReadOptions& options,
                                         std::vector<std::string>* warnings) {
  VALVEMAP_CHECK(!table.signals.empty());
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  Recording recording;
  recording.source = source;
  for (const NamedText& text : table.texts) {
    recording.metadata.push_back(ParseMetadata(text.key, text.text, VariablePrefix(source, text.key), warnings));
  }

  const std::size_t length = table.signals.front().values.size();
  for (std::size_t c = 0; c < table.signals.size(); ++c) {
    const NamedSignal& signal = table.signals[c];
    VALVEMAP_CHECK(signal.values.size() == length);
    const NameAndUnit split = SplitNameAndUnit(signal.header);
    Column column;
    column.field = c;
    column.header = signal.header;
    column.name = std::string(split.name);
    column.unit_text = signal.unit.empty() ? std::string(split.unit) : signal.unit;
    column.variable = signal.variable;
    recording.columns.push_back(std::move(column));
  }
  const HeaderLocation where = [&](std::size_t c, bool) { return VariablePrefix(source, table.signals[c].variable); };
  if (Expected<void> roles = AssignRoles(source, where, options, &recording.columns); !roles) {
    return std::unexpected(roles.error());
  }
  if (Expected<void> units = AssignUnits(source, where, options, &recording.columns, warnings); !units) {
    return std::unexpected(units.error());
  }

  // Rows with a NaN anywhere are dropped as the CSV reader drops them; the rest go to SI.
  std::optional<std::size_t> time_column;
  for (std::size_t c = 0; c < recording.columns.size(); ++c) {
    if (recording.columns[c].role == Role::kTime) time_column = c;
    recording.columns[c].values.reserve(length);
  }
  std::optional<std::size_t> first_dropped;
  for (std::size_t row = 0; row < length; ++row) {
    bool missing = false;
    for (std::size_t c = 0; c < table.signals.size(); ++c) {
      if (!std::isnan(table.signals[c].values[row])) continue;
      if (options.strict) {
        return BadInput(where(c, false) + ": NaN at sample " + std::to_string(row + 1) + " (--strict)");
      }
      missing = true;
    }
    if (missing) {
      if (!first_dropped) first_dropped = row;
      ++recording.dropped_rows;
      continue;
    }
    for (std::size_t c = 0; c < table.signals.size(); ++c) {
      Column& column = recording.columns[c];
      const double si = column.unit.ToSi(table.signals[c].values[row]);
      if (time_column == c && !column.values.empty() && !(si > column.values.back())) {
        return BadInput(where(c, false) + ": time not strictly increasing (t = " + SixDigits(si) + " s after " +
                        SixDigits(column.values.back()) + " s, sample " + std::to_string(row + 1) + ")");
      }
      column.values.push_back(si);
    }
    ++recording.rows;
  }
  if (recording.dropped_rows > 0) {
    warnings->push_back(source + ": dropped " + std::to_string(recording.dropped_rows) + " row" +
                        (recording.dropped_rows == 1 ? "" : "s") + " with a NaN value (first at sample " +
                        std::to_string(*first_dropped + 1) + ")");
  }
  if (recording.rows == 0) {
    return BadInput(source + ": no samples (" +
                    (length == 0 ? std::string("the signals are empty") : "every row has a NaN") + ")");
  }
  if (Expected<void> complete = CompleteRecording(options, &recording); !complete) {
    return std::unexpected(complete.error());
  }
  return recording;
}

}  // namespace valvemap
