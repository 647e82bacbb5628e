#include "log/csv_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>

#include "base/number_text.h"
#include "base/parallel_chunks.h"
#include "log/text.h"

namespace valvemap {
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

// A regular file's bytes mapped read-only: parsed in the page cache, without the copy into a
// zero-filled buffer (a third of the ingestion time of a 16 MB file is that buffer's page
// faults). Not mapped (a pipe, an empty file, any failure): the caller reads the stream.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    struct stat status;
    if (::fstat(fd, &status) == 0 && S_ISREG(status.st_mode) && status.st_size > 0) {
      const auto size = static_cast<std::size_t>(status.st_size);
      void* data = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
      if (data != MAP_FAILED) {
        ::madvise(data, size, MADV_SEQUENTIAL);
        data_ = data;
        size_ = size;
      }
    }
    ::close(fd);
  }
  ~MappedFile() {
    if (data_ != nullptr) ::munmap(data_, size_);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  bool mapped() const { return data_ != nullptr; }
  std::string_view text() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  std::size_t size_ = 0;
};

// 1-based column of byte `offset` in `line`, counting UTF-8 characters (so "°C" is one).
long CharacterColumn(std::string_view line, std::size_t offset) {
  long column = 1;
  for (std::size_t i = 0; i < offset && i < line.size(); ++i) {
    if ((static_cast<unsigned char>(line[i]) & 0xC0) != 0x80) ++column;
  }
  return column;
}

// Walks `text` line by line: '\n' ends a line, a '\r' before it is dropped; numbers are 1-based.
class LineCursor {
 public:
  // `first_line` - 1 is the number of the line before `text` (its first line is numbered first_line).
  explicit LineCursor(std::string_view text, long first_line = 1) : text_(text), line_number_(first_line - 1) {}

  bool Next(std::string_view* line, long* number) {
    if (position_ >= text_.size()) return false;
    const char* begin = text_.data() + position_;
    const void* newline = std::memchr(begin, '\n', text_.size() - position_);
    const std::size_t length =
        newline == nullptr ? text_.size() - position_ : static_cast<const char*>(newline) - begin;
    position_ += length + 1;
    *line = std::string_view(begin, length);
    if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
    *number = ++line_number_;
    return true;
  }

  // The text not yet walked.
  std::string_view Rest() const { return position_ >= text_.size() ? std::string_view() : text_.substr(position_); }
  long line_number() const { return line_number_; }

 private:
  std::string_view text_;
  std::size_t position_ = 0;
  long line_number_ = 0;
};

// TrimSpaces, with a fast path for the common cell that has no padding.
std::string_view TrimCell(std::string_view cell) {
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  if (!cell.empty() && !space(cell.front()) && !space(cell.back())) return cell;
  return TrimSpaces(cell);
}

bool IsBlank(std::string_view line) { return TrimSpaces(line).empty(); }

bool IsComment(std::string_view line) {
  const std::string_view trimmed = TrimSpaces(line);
  return !trimmed.empty() && trimmed.front() == '#';
}

std::string_view StripQuotes(std::string_view cell) {
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
    return cell.substr(1, cell.size() - 2);
  }
  return cell;
}

// The delimiter that occurs most often in the header; ties go to tab, then ';', then ','.
// A header with none of them is a single column (',' then, which it does not contain).
char DetectDelimiter(std::string_view header) {
  char best = ',';
  std::ptrdiff_t best_count = 0;
  for (const char candidate : {'\t', ';', ','}) {
    const std::ptrdiff_t count = std::count(header.begin(), header.end(), candidate);
    if (count > best_count) {
      best = candidate;
      best_count = count;
    }
  }
  return best;
}

// Appends the cells of `line` (split at `delimiter`, not trimmed) with their byte offsets.
void SplitCells(std::string_view line, char delimiter, std::vector<std::string_view>* cells,
                std::vector<std::size_t>* offsets) {
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    cells->push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    offsets->push_back(start);
    if (end == std::string_view::npos) return;
    start = end + 1;
  }
}

std::string Quoted(std::string_view text) { return "\"" + std::string(text) + "\""; }

std::string HeaderList(const std::vector<Column>& columns) {
  std::string list;
  for (const Column& column : columns) {
    if (!list.empty()) list += ", ";
    list += Quoted(column.header);
  }
  return list;
}

std::string RoleList(const std::vector<Role>& roles, std::string_view quote = "") {
  std::string list;
  for (const Role role : roles) {
    if (!list.empty()) list += ", ";
    list += std::string(quote) + std::string(ToString(role)) + std::string(quote);
  }
  return list;
}

// Why `unit` cannot be the unit of a column with `role`, or nothing when it can.
std::optional<std::string> UnitMismatch(Role role, const Unit& unit) {
  const Quantity needed = RoleQuantity(role);
  if (unit.quantity == needed) return std::nullopt;
  return Quoted(unit.symbol) + " is a " + std::string(ToString(unit.quantity)) + " unit; role '" +
         std::string(ToString(role)) + "' needs a " + std::string(ToString(needed)) + " unit";
}

// Parses the number at the start of `text` the way a rig writes it: optional sign (a leading
// '+' too), decimal or exponent form, "nan"/"NaN" for a missing sample. Returns where the
// number ends, or nullptr when `text` does not start with one.
const char* ParseLeadingNumber(std::string_view text, double* value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (end - begin >= 2 && *begin == '+' && begin[1] != '-') ++begin;
  const auto result = std::from_chars(begin, end, *value);
  return result.ec == std::errc() ? result.ptr : nullptr;
}

// True when all of `text` is one number (NaN included, infinities not).
bool ParseNumber(std::string_view text, double* value) {
  return ParseLeadingNumber(text, value) == text.data() + text.size() && !std::isinf(*value);
}

// What the data rows need from the header.
struct RowFormat {
  char delimiter = ',';
  std::size_t width = 0;
  std::vector<double> scale, offset;  // per column, the affine map to SI
  std::optional<std::size_t> time_column;
  bool strict = false;
};

// The error of a time column that does not rise: within a part (ParseRows) and where two parts
// meet (ReadRows). Times [s].
std::string TimeNotIncreasing(double now_s, double previous_s) {
  return "time not strictly increasing (t = " + SixDigits(now_s) + " s after " + SixDigits(previous_s) + " s)";
}

// A data-row error: "source:line:column: what", or "source:line: what" where column is 0.
struct RowError {
  long line = 0, column = 0;
  std::string what;
};

// The data rows of one contiguous run of whole lines (a part of the file), written into the
// shared columns from row `first_row` on; line numbers as the part's cursor counts them.
struct RowPart {
  std::string_view text;
  long first_line = 0;  // the number of the part's first line
  std::size_t first_row = 0;
  std::size_t lines = 0;  // the part's lines: at most this many rows
  std::size_t rows = 0, dropped_rows = 0;
  long first_dropped_line = 0, last_line = 0;
  std::vector<Recording::LineRun> line_runs;             // rows counted from first_row
  std::vector<std::pair<std::size_t, long>> long_steps;  // cells counted from first_row * width
  std::optional<RowError> error;
};

// Lines in `text`: its '\n' bytes, counted 8 at a time (std::count goes byte by byte, a
// tenth of the parse), plus an unterminated last line. In a word w, the bytes of
// v = w ^ 0x0A0A... that are zero are the newlines; ~(((v & 0x7F..) + 0x7F..) | v | 0x7F..)
// has 0x80 exactly there (the sum cannot carry from one byte into the next).
std::size_t CountLines(std::string_view text) {
  constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL, kNewlines = 0x0A0A0A0A0A0A0A0AULL;
  constexpr std::uint64_t kByteSum = 0x0101010101010101ULL;  // (flags * kByteSum) >> 56 adds the 8 bytes
  std::size_t newlines = 0, i = 0;
  for (; i + 8 <= text.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, text.data() + i, sizeof word);
    const std::uint64_t v = word ^ kNewlines;
    const std::uint64_t zero_bytes = ~(((v & kLow7) + kLow7) | v | kLow7);
    newlines += static_cast<std::size_t>(((zero_bytes >> 7) * kByteSum) >> 56);
  }
  for (; i < text.size(); ++i) newlines += text[i] == '\n' ? 1 : 0;
  return newlines + (!text.empty() && text.back() != '\n' ? 1 : 0);
}

// Parses the rows of `part` into values[c][first_row + r] and steps[(first_row + r) * width + c]
// (both sized for part->lines rows from first_row); stops at the part's first error.
void ParseRows(const RowFormat& format, const std::vector<double*>& values, std::uint8_t* steps, RowPart* part) {
  const std::size_t width = format.width;
  LineCursor cursor(part->text, part->first_line);
  std::string_view line;
  long line_number = 0;
  std::vector<double> row(width);
  std::vector<std::size_t> number_start(width);  // byte offsets in the line
  long last_row_line = 0;
  while (cursor.Next(&line, &line_number)) {
    // A line starting with a number's character is neither blank nor a comment (fast path).
    const bool plain = !line.empty() && line.front() != ' ' && line.front() != '\t' && line.front() != '#';
    if (!plain && (IsBlank(line) || IsComment(line))) continue;
    bool missing = false;
    std::size_t start = 0;
    for (std::size_t c = 0; c < width; ++c) {
      const std::size_t end = line.find(format.delimiter, start);
      if ((end == std::string_view::npos) != (c + 1 == width)) {
        const auto cell_count = static_cast<std::size_t>(std::count(line.begin(), line.end(), format.delimiter)) + 1;
        part->error = RowError{
            line_number, 0,
            "expected " + std::to_string(width) + " cells as in the header, got " + std::to_string(cell_count)};
        return;
      }
      const std::string_view raw = line.substr(start, end - start);
      const std::string_view cell = StripQuotes(TrimCell(raw));
      number_start[c] = static_cast<std::size_t>(cell.data() - line.data());
      double value = 0.0;
      const bool parsed = !cell.empty() && ParseNumber(cell, &value);
      if (!parsed || std::isnan(value)) {
        const bool bad_number = !cell.empty() && !parsed;
        if (bad_number || format.strict) {
          part->error = RowError{line_number, CharacterColumn(line, number_start[c]),
                                 bad_number ? "expected a number, got " + Quoted(cell)
                                 : parsed   ? "NaN cell (--strict)"
                                            : "empty cell (--strict)"};
          return;
        }
        missing = true;
      }
      row[c] = value * format.scale[c] + format.offset[c];
      start = end + 1;
    }
    if (missing) {
      if (part->dropped_rows++ == 0) part->first_dropped_line = line_number;
      continue;
    }
    VALVEMAP_CHECK(part->rows < part->lines);  // CountLines counts the lines the cursor walks
    const std::size_t r = part->first_row + part->rows;
    if (format.time_column && part->rows > 0) {
      const double previous = values[*format.time_column][r - 1];
      if (!(row[*format.time_column] > previous)) {
        part->error = RowError{line_number, 0, TimeNotIncreasing(row[*format.time_column], previous)};
        return;
      }
    }
    for (std::size_t c = 0; c < width; ++c) values[c][r] = row[c];
    // Source positions (recording.h). A kept row's cells are numbers, so bytes are characters.
    if (line_number != last_row_line + 1 || part->rows == 0) part->line_runs.push_back({part->rows, line_number});
    last_row_line = line_number;
    part->last_line = line_number;
    std::size_t previous_column = 0;
    for (std::size_t c = 0; c < width; ++c) {
      const std::size_t column = number_start[c] + 1;  // 1-based
      const std::size_t step = column - previous_column;
      previous_column = column;
      const std::size_t cell = part->rows * width + c;
      if (step >= Recording::kLongStep) part->long_steps.emplace_back(cell, static_cast<long>(step));
      steps[r * width + c] = static_cast<std::uint8_t>(std::min<std::size_t>(step, Recording::kLongStep));
    }
    ++part->rows;
  }
}

// The data rows from `rows_text` on (the text after the header line, whose number is
// `header_line`) into `recording`'s columns, in the parts SplitRows cuts: the first error in
// file order as the whole file numbers its lines, whichever part found it.
//   Parts: 2 from kMinSplitBytes of rows on, so that the two halves parse on two threads (the
//   numbers are parsed exactly: the recording is the same on any thread count). 1 MiB is about
//   50,000 rows of three numbers, 3 ms to parse, some 50 times a thread's start and join.
constexpr std::size_t kMinSplitBytes = std::size_t{1} << 20;

std::vector<RowPart> SplitRows(std::string_view rows_text) {
  std::vector<RowPart> parts(1);
  parts[0].text = rows_text;
  if (rows_text.size() < kMinSplitBytes) return parts;
  const std::size_t newline = rows_text.find('\n', rows_text.size() / 2);
  if (newline == std::string_view::npos || newline + 1 == rows_text.size()) return parts;
  parts.resize(2);
  parts[0].text = rows_text.substr(0, newline + 1);  // whole lines: the second part starts a line
  parts[1].text = rows_text.substr(newline + 1);
  return parts;
}

Expected<void> ReadRows(std::string_view rows_text, long header_line, const RowFormat& format, Recording* recording,
                        long* first_dropped_line) {
  std::vector<RowPart> parts = SplitRows(rows_text);
  const unsigned threads = DefaultThreads();
  RunChunks(parts.size(), threads, [&](std::size_t p) { parts[p].lines = CountLines(parts[p].text); });
  std::size_t capacity = 0;
  long line = header_line;
  for (RowPart& part : parts) {
    part.first_row = capacity;
    part.first_line = line + 1;
    capacity += part.lines;
    line += static_cast<long>(part.lines);
  }
  const std::size_t width = format.width;
  // Sized once; the sizing (the first touch of fresh pages, which the kernel clears) shared
  // among the threads too.
  RunChunks(width + 1, threads, [&](std::size_t c) {
    if (c < width) {
      recording->columns[c].values.resize(capacity);
    } else {
      recording->cell_steps.resize(capacity * width);
    }
  });
  std::vector<double*> values(width);
  for (std::size_t c = 0; c < width; ++c) values[c] = recording->columns[c].values.data();
  RunChunks(parts.size(), threads,
            [&](std::size_t p) { ParseRows(format, values, recording->cell_steps.data(), &parts[p]); });

  // Joined in file order, as one pass over the file would have met them.
  const std::string& source = recording->source;
  auto error_at = [&](const RowError& error) {
    const std::string line_text = source + ":" + std::to_string(error.line);
    return BadInput(error.column > 0 ? line_text + ":" + std::to_string(error.column) + ": " + error.what
                                     : line_text + ": " + error.what);
  };
  long last_row_line = 0;
  for (const RowPart& part : parts) {
    if (part.rows > 0 && recording->rows > 0) {
      if (format.time_column) {  // the one check that spans the parts
        const std::vector<double>& t = recording->columns[*format.time_column].values;
        const double previous = t[recording->rows - 1], now = t[part.first_row];
        if (!(now > previous)) {
          return error_at({part.line_runs.front().line, 0, TimeNotIncreasing(now, previous)});
        }
      }
    }
    if (part.error) return error_at(*part.error);
    if (part.dropped_rows > 0 && recording->dropped_rows == 0) {
      *first_dropped_line = part.first_dropped_line;
    }
    recording->dropped_rows += part.dropped_rows;
    if (part.rows == 0) continue;
    // The part's rows move down to follow the rows before them (where those had skipped lines).
    const std::size_t to = recording->rows;
    if (to != part.first_row) {
      for (std::size_t c = 0; c < width; ++c) {
        std::copy_n(values[c] + part.first_row, part.rows, values[c] + to);
      }
      std::copy_n(recording->cell_steps.begin() + static_cast<std::ptrdiff_t>(part.first_row * width),
                  part.rows * width, recording->cell_steps.begin() + static_cast<std::ptrdiff_t>(to * width));
    }
    for (const Recording::LineRun& run : part.line_runs) {
      if (run.row == 0 && to > 0 && run.line == last_row_line + 1) continue;  // continues the last run
      recording->line_runs.push_back({to + run.row, run.line});
    }
    for (const auto& [cell, step] : part.long_steps) recording->long_steps.emplace_back(to * width + cell, step);
    last_row_line = part.last_line;
    recording->rows += part.rows;
  }
  for (std::size_t c = 0; c < width; ++c) recording->columns[c].values.resize(recording->rows);
  recording->cell_steps.resize(recording->rows * width);
  return {};
}

}  // namespace

// "# key: value" metadata (see recording.h). The key may carry its unit, "# ps [bar]: 210"; the
// value may, "# ps: 210 bar" or "# ps: 210 [bar]". A value that is a number followed by one
// word that is no known unit stays text, with a warning.
MetadataEntry ParseMetadata(std::string_view raw_key, std::string_view value_text, const std::string& where,
                            std::vector<std::string>* warnings) {
  MetadataEntry entry;
  entry.raw_key = std::string(raw_key);
  const NameAndUnit key = SplitNameAndUnit(raw_key);
  entry.key = NormaliseKey(key.name);
  entry.text = std::string(value_text);

  double number = 0.0;
  const char* number_end = ParseLeadingNumber(value_text, &number);
  if (number_end == nullptr || !std::isfinite(number)) return entry;
  std::string_view rest = TrimSpaces(value_text.substr(static_cast<std::size_t>(number_end - value_text.data())));
  if (!rest.empty() && rest.front() != '[' && rest.front() != '(' &&
      (rest.front() == '-' || rest.front() == ':' || rest.front() == '.' ||
       (rest.front() >= '0' && rest.front() <= '9'))) {
    return entry;  // a date, a time of day, a version: text
  }
  if (rest.size() >= 2 &&
      ((rest.front() == '[' && rest.back() == ']') || (rest.front() == '(' && rest.back() == ')'))) {
    rest = TrimSpaces(rest.substr(1, rest.size() - 2));
  }
  const std::string_view unit_text = rest.empty() ? key.unit : rest;
  if (unit_text.empty()) {
    entry.value = number;
    return entry;
  }
  if (unit_text.find(' ') != std::string_view::npos) return entry;  // "3 bar gauge": text
  Expected<Unit> unit = ParseUnit(unit_text);
  if (!unit) {
    warnings->push_back(where + ": metadata \"" + std::string(raw_key) + "\": " +
                        unit.error().message.substr(0, unit.error().message.find(" (known")) + "; kept as text");
    return entry;
  }
  entry.value = unit->ToSi(number);
  entry.unit = *unit;
  return entry;
}

// Assigns roles to `columns`: --column overrides first, then what the headers name
// (MatchRoles; roles given by --column are not looked for). Errors name the header.
Expected<void> AssignRoles(const std::string& source, const HeaderLocation& where, const ReadOptions& options,
                           std::vector<Column>* columns) {
  std::vector<bool> overridden(columns->size(), false);
  for (const auto& [role, wanted] : options.column_overrides) {
    std::vector<std::size_t> matches;
    for (std::size_t c = 0; c < columns->size(); ++c) {
      const Column& column = (*columns)[c];
      if (column.header == TrimSpaces(wanted) || column.name == TrimSpaces(wanted)) matches.push_back(c);
    }
    const std::string flag = "--column " + std::string(ToString(role)) + "=" + Quoted(wanted);
    if (matches.empty()) {
      return UsageError(source + ": " + flag + " matches no header (headers found: " + HeaderList(*columns) + ")");
    }
    if (matches.size() > 1) {
      return UsageError(source + ": " + flag + " matches more than one header (columns " +
                        std::to_string(matches[0] + 1) + " and " + std::to_string(matches[1] + 1) + ")");
    }
    Column& column = (*columns)[matches.front()];
    if (overridden[matches.front()]) {
      return UsageError(source + ": " + flag + " names the column already given to role '" +
                        std::string(ToString(*column.role)) + "'");
    }
    overridden[matches.front()] = true;
    column.role = role;
    column.role_match = "--column";
  }

  // What each other header names: an error when it names more than one role.
  std::vector<std::optional<RoleMatch>> named(columns->size());
  for (std::size_t c = 0; c < columns->size(); ++c) {
    if (overridden[c]) continue;
    std::vector<RoleMatch> matches = MatchRoles((*columns)[c].name);
    std::erase_if(matches, [&](const RoleMatch& m) { return options.column_overrides.contains(m.role); });
    if (matches.size() > 1) {
      const std::string& name = (*columns)[c].header;
      std::string list, flags;
      for (const RoleMatch& match : matches) {
        const std::string role(ToString(match.role));
        list += (list.empty() ? "'" : ", '") + role + "' (" + match.Describe() + ")";
        flags += (flags.empty() ? "--column " : " or --column ") + role + "=" + Quoted(name);
      }
      return BadInput(where(c, false) + ": header " + Quoted(name) + " names more than one role: " + list +
                      "; choose one with " + flags);
    }
    if (matches.size() == 1) named[c] = std::move(matches.front());
  }

  for (const Role role : AllRoles()) {
    std::vector<std::size_t> candidates;
    for (std::size_t c = 0; c < columns->size(); ++c) {
      if (named[c] && named[c]->role == role) candidates.push_back(c);
    }
    if (candidates.size() > 1) {
      std::string list;
      for (const std::size_t c : candidates) {
        if (!list.empty()) list += ", ";
        list += Quoted((*columns)[c].header) + " (column " + std::to_string(c + 1) + ")";
      }
      const std::size_t second = candidates[1];
      return BadInput(where(second, false) + ": ambiguous columns for role '" + std::string(ToString(role)) +
                      "': " + list + "; choose one with --column " + std::string(ToString(role)) + "=HEADER");
    }
    if (candidates.size() == 1) {
      Column& column = (*columns)[candidates.front()];
      column.role = role;
      column.role_match = named[candidates.front()]->Describe();
    }
  }
  return {};
}

Expected<void> AssignUnits(const std::string& source, const HeaderLocation& where, const ReadOptions& options,
                           std::vector<Column>* columns, std::vector<std::string>* warnings) {
  for (std::size_t c = 0; c < columns->size(); ++c) {
    Column& column = (*columns)[c];
    const auto unit_override = column.role ? options.unit_overrides.find(*column.role) : options.unit_overrides.end();
    if (unit_override != options.unit_overrides.end()) {
      Expected<Unit> unit = ParseUnit(unit_override->second);
      VALVEMAP_CHECK(unit.has_value());  // ReadOptions::Validate() has checked it
      column.unit = *unit;
    } else if (!column.unit_text.empty()) {
      Expected<Unit> unit = ParseUnit(column.unit_text);
      if (!unit) return BadInput(where(c, true) + ": " + unit.error().message);
      column.unit = *unit;
    } else if (column.role) {
      column.unit = SiUnit(RoleQuantity(*column.role));
      warnings->push_back(source + ": column " + Quoted(column.header) + " has no unit; assuming " +
                          column.unit.symbol + " (SI)");
    } else {
      column.unit = SiUnit(Quantity::kDimensionless);
      warnings->push_back(source + ": column " + Quoted(column.header) +
                          " has no unit and no role; values taken as written");
    }
    if (column.role) {
      if (const auto mismatch = UnitMismatch(*column.role, column.unit)) {
        return BadInput(where(c, true) + ": column " + Quoted(column.header) + ": unit " + *mismatch);
      }
    }
  }
  return {};
}

Expected<void> ReadOptions::Validate() const {
  for (const auto& [role, symbol] : unit_overrides) {
    const std::string flag = "--unit " + std::string(ToString(role)) + "=" + symbol;
    Expected<Unit> unit = ParseUnit(symbol);
    if (!unit) return UsageError(flag + ": " + unit.error().message);
    if (const auto mismatch = UnitMismatch(role, *unit)) return UsageError(flag + ": " + *mismatch);
  }
  return {};
}

Expected<std::map<Role, std::string>> ParseRoleAssignments(const std::vector<std::string>& items) {
  std::map<Role, std::string> assignments;
  for (const std::string& item : items) {
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == item.size()) {
      return UsageError("expected ROLE=VALUE, got " + Quoted(item));
    }
    const std::string name = item.substr(0, equals);
    const std::optional<Role> role = RoleFromString(name);
    if (!role) {
      return UsageError("unknown role " + Quoted(name) + " in " + Quoted(item) + " (roles: " + RoleList(AllRoles()) +
                        ")");
    }
    if (const auto [it, inserted] = assignments.emplace(*role, item.substr(equals + 1)); !inserted) {
      return UsageError("role '" + name + "' given twice (" + Quoted(name + "=" + it->second) + ", " + Quoted(item) +
                        ")");
    }
  }
  return assignments;
}

Expected<void> CompleteRecording(const ReadOptions& options, Recording* recording) {
  // dp = p1 - p2 where the rig logged the two port pressures only.
  if (!recording->Has(Role::kPressureDrop) && recording->Has(Role::kPressureA) && recording->Has(Role::kPressureB)) {
    Column dp;
    dp.header = std::string(kDerivedDpHeader);
    dp.name = "dp";
    dp.unit = SiUnit(Quantity::kPressure);
    dp.role = Role::kPressureDrop;
    dp.role_match = "p1 - p2";
    dp.field = recording->Find(Role::kPressureA)->field;  // located at its p1 cell
    const std::span<const double> p1 = recording->Values(Role::kPressureA);
    const std::span<const double> p2 = recording->Values(Role::kPressureB);
    dp.values.resize(recording->rows);
    for (std::size_t i = 0; i < recording->rows; ++i) dp.values[i] = p1[i] - p2[i];
    recording->columns.push_back(std::move(dp));
  }

  std::vector<Role> missing_roles;
  for (const Role role : options.required_roles) {
    if (!recording->Has(role)) missing_roles.push_back(role);
  }
  if (!missing_roles.empty()) {
    return BadInput(recording->source + ": missing column" + (missing_roles.size() == 1 ? "" : "s") + " for role" +
                    (missing_roles.size() == 1 ? " " : "s ") + RoleList(missing_roles, "'") + " (needed: " +
                    RoleList(options.required_roles) + "; headers found: " + HeaderList(recording->columns) + ")");
  }
  return {};
}

Expected<Recording> ParseRecording(std::string_view text, const std::string& source, const ReadOptions& options,
                                   std::vector<std::string>* warnings) {
  if (Expected<void> valid = options.Validate(); !valid) return std::unexpected(valid.error());
  if (text.starts_with(kUtf8ByteOrderMark)) text.remove_prefix(kUtf8ByteOrderMark.size());

  Recording recording;
  recording.source = source;
  LineCursor cursor(text);
  std::string_view line;
  long line_number = 0;

  // '#' lines before the header: metadata "key: value", other comments.
  bool have_header = false;
  while (cursor.Next(&line, &line_number)) {
    if (IsBlank(line)) continue;
    if (!IsComment(line)) {
      have_header = true;
      break;
    }
    const std::string_view body = TrimSpaces(TrimSpaces(line).substr(1));
    const std::size_t colon = body.find(':');
    if (colon == std::string_view::npos || TrimSpaces(body.substr(0, colon)).empty()) {
      recording.comments.emplace_back(body);
      continue;
    }
    recording.metadata.push_back(ParseMetadata(TrimSpaces(body.substr(0, colon)), TrimSpaces(body.substr(colon + 1)),
                                               source + ":" + std::to_string(line_number), warnings));
  }
  if (!have_header) return BadInput(source + ": empty file (no header row)");

  // The header row.
  const std::string_view header = line;
  const long header_line = line_number;
  const char delimiter = DetectDelimiter(header);
  std::vector<std::string_view> cells;
  std::vector<std::size_t> header_offsets;
  SplitCells(header, delimiter, &cells, &header_offsets);
  std::vector<std::size_t> unit_offsets;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string_view trimmed = TrimSpaces(cells[c]);
    const std::string_view unquoted = StripQuotes(trimmed);
    header_offsets[c] += static_cast<std::size_t>(unquoted.data() - cells[c].data());
    const NameAndUnit split = SplitNameAndUnit(unquoted);
    Column column;
    column.field = c;
    column.header = std::string(unquoted);
    column.name = std::string(split.name);
    column.unit_text = std::string(split.unit);
    recording.columns.push_back(std::move(column));
    unit_offsets.push_back(split.unit_offset);
  }
  const HeaderLocation where = [&](std::size_t c, bool at_unit) {
    const std::size_t offset = header_offsets[c] + (at_unit ? unit_offsets[c] : 0);
    return source + ":" + std::to_string(header_line) + ":" + std::to_string(CharacterColumn(header, offset));
  };
  if (Expected<void> roles = AssignRoles(source, where, options, &recording.columns); !roles) {
    return std::unexpected(roles.error());
  }
  if (Expected<void> units = AssignUnits(source, where, options, &recording.columns, warnings); !units) {
    return std::unexpected(units.error());
  }

  // Data rows. Per column the affine map to SI; the time column for the monotonicity check.
  RowFormat format;
  format.delimiter = delimiter;
  format.width = recording.columns.size();
  format.strict = options.strict;
  for (std::size_t c = 0; c < format.width; ++c) {
    const Column& column = recording.columns[c];
    format.scale.push_back(column.unit.scale);
    format.offset.push_back(column.unit.offset);
    if (column.role == Role::kTime) format.time_column = c;
  }
  recording.fields = format.width;
  long first_dropped_line = 0;
  if (Expected<void> rows = ReadRows(cursor.Rest(), header_line, format, &recording, &first_dropped_line); !rows) {
    return std::unexpected(rows.error());
  }
  if (recording.dropped_rows > 0) {
    warnings->push_back(source + ": dropped " + std::to_string(recording.dropped_rows) + " row" +
                        (recording.dropped_rows == 1 ? "" : "s") + " with an empty or NaN cell (first at line " +
                        std::to_string(first_dropped_line) + ")");
  }
  if (recording.rows == 0) {
    return BadInput(source + ": no data rows after the header (line " + std::to_string(header_line) + ")");
  }

  if (Expected<void> complete = CompleteRecording(options, &recording); !complete) {
    return std::unexpected(complete.error());
  }
  return recording;
}

Expected<Recording> ReadRecording(const std::string& path, const ReadOptions& options,
                                  std::vector<std::string>* warnings) {
  if (const MappedFile mapped(path); mapped.mapped()) {
    return ParseRecording(mapped.text(), path, options, warnings);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return BadInput("cannot open " + path + ": " + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  std::string text(static_cast<std::size_t>(std::max<std::streamoff>(size, 0)), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    return BadInput("cannot read " + path + ": " + std::strerror(errno));
  }
  return ParseRecording(text, path, options, warnings);
}

}  // namespace valvemap
