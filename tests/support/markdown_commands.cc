#include "markdown_commands.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <regex>
#include <sstream>

namespace valvemap::testing {
namespace {

struct Line {
  int number = 0;
  std::string text;
  bool fenced = false;   // inside a fenced block, or one of its fence lines
  std::string language;  // the block's info string (first word), for lines inside one
};

// Splits the page into lines and marks the fenced blocks (``` or ~~~, closed by a fence of the
// same character at least as long).
std::vector<Line> Lines(const std::string& markdown) {
  static const std::regex kFence(R"(^ {0,3}(`{3,}|~{3,})\s*([A-Za-z0-9_+-]*).*$)");
  std::vector<Line> lines;
  std::istringstream in(markdown);
  std::string text;
  std::string open_fence;
  std::string language;
  for (int number = 1; std::getline(in, text); ++number) {
    std::smatch fence;
    const bool is_fence = std::regex_match(text, fence, kFence);
    if (open_fence.empty() && is_fence) {
      open_fence = fence[1];
      language = fence[2];
      lines.push_back({number, text, true, ""});
    } else if (!open_fence.empty() && is_fence && fence[1].str()[0] == open_fence[0] &&
               fence[1].length() >= static_cast<std::ptrdiff_t>(open_fence.size()) && fence[2].length() == 0) {
      open_fence.clear();
      lines.push_back({number, text, true, ""});
    } else {
      lines.push_back({number, text, !open_fence.empty(), open_fence.empty() ? "" : language});
    }
  }
  return lines;
}

// GitHub's slug: lower case, everything but letters, digits, spaces, - and _ removed (bytes of
// non-ASCII characters kept), spaces to -.
std::string Slug(const std::string& heading) {
  std::string slug;
  for (const char c : heading) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x80 || std::isalnum(byte) || c == '-' || c == '_') {
      slug += static_cast<char>(std::tolower(byte));
    } else if (c == ' ') {
      slug += '-';
    }
  }
  return slug;
}

// Removes code spans (`...`, ``...``), keeping the line breaks so line numbers stay right.
std::string WithoutCodeSpans(const std::string& text) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] != '`') {
      out += text[i++];
      continue;
    }
    std::size_t run = 0;
    while (i + run < text.size() && text[i + run] == '`') ++run;
    const std::string ticks(run, '`');
    const std::size_t close = text.find(ticks, i + run);
    if (close == std::string::npos) {
      out += ticks;
      i += run;
      continue;
    }
    for (std::size_t j = i; j < close + run; ++j) out += text[j] == '\n' ? '\n' : ' ';
    i = close + run;
  }
  return out;
}

bool IsShell(const std::string& language) { return language == "sh" || language == "bash" || language == "shell"; }

// Splits one logical shell line into simple commands; `heredoc` receives the here-document
// delimiters it opens, in order.
std::vector<std::vector<std::string>> SplitCommands(const std::string& line, std::vector<std::string>& heredoc) {
  std::vector<std::vector<std::string>> commands(1);
  std::string word;
  bool in_word = false;
  bool drop_next_word = false;     // the target of a redirection
  bool heredoc_next_word = false;  // the delimiter of a here-document
  auto end_word = [&] {
    if (!in_word) return;
    if (heredoc_next_word) {
      heredoc.push_back(word);
    } else if (!drop_next_word) {
      commands.back().push_back(word);
    }
    drop_next_word = heredoc_next_word = false;
    word.clear();
    in_word = false;
  };
  auto end_command = [&] {
    end_word();
    if (!commands.back().empty()) commands.emplace_back();
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\'' || c == '"') {
      const std::size_t close = line.find(c, i + 1);
      const std::size_t end = close == std::string::npos ? line.size() : close;
      word += line.substr(i + 1, end - i - 1);
      in_word = true;
      i = end;
    } else if (c == '\\' && i + 1 < line.size()) {
      word += line[++i];
      in_word = true;
    } else if (c == ' ' || c == '\t') {
      end_word();
    } else if (c == '#' && !in_word) {
      break;
    } else if (c == ';' || c == '|' || c == '&') {
      if (c == '&' && i > 0 && line[i - 1] == '>') continue;  // >&FILE: part of the redirection
      end_command();
      if (i + 1 < line.size() && (line[i + 1] == c)) ++i;
    } else if (c == '>' || c == '<') {
      // A descriptor number just before (2>) is part of the redirection, not a word.
      if (in_word && word.find_first_not_of("0123456789") == std::string::npos) {
        word.clear();
        in_word = false;
      }
      end_word();
      if (c == '<' && i + 1 < line.size() && line[i + 1] == '<') {
        ++i;
        heredoc_next_word = true;
      } else {
        if (i + 1 < line.size() && line[i + 1] == '>') ++i;
        if (i + 2 < line.size() && line[i + 1] == '&' && std::isdigit(static_cast<unsigned char>(line[i + 2]))) {
          i += 2;  // >&1 names no file
        } else {
          drop_next_word = true;
        }
      }
    } else {
      word += c;
      in_word = true;
    }
  }
  end_word();
  if (commands.back().empty()) commands.pop_back();
  return commands;
}

// Drops assignments and the prefixes that only run the program that follows them.
void DropPrefixes(std::vector<std::string>& words) {
  static const std::regex kAssignment(R"(^[A-Za-z_][A-Za-z0-9_]*=.*$)");
  static const std::vector<std::string> kPrefixes = {"env", "time", "/usr/bin/time", "do", "then", "else", "!",
                                                     "(",   "{"};
  std::size_t first = 0;
  while (first < words.size() && (std::regex_match(words[first], kAssignment) ||
                                  std::find(kPrefixes.begin(), kPrefixes.end(), words[first]) != kPrefixes.end())) {
    ++first;
  }
  words.erase(words.begin(), words.begin() + static_cast<std::ptrdiff_t>(first));
}

bool QuotesOpen(const std::string& text) {
  char open = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (open != 0) {
      if (c == open) open = 0;
    } else if (c == '\\') {
      ++i;
    } else if (c == '\'' || c == '"') {
      open = c;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ')) {
      return false;  // a comment: its quotes do not count
    }
  }
  return open != 0;
}

}  // namespace

std::set<std::string> HeadingAnchors(const std::string& markdown) {
  static const std::regex kHeading(R"(^ {0,3}#{1,6}\s+(.*?)\s*#*\s*$)");
  std::set<std::string> anchors;
  std::map<std::string, int> seen;
  for (const Line& line : Lines(markdown)) {
    std::smatch heading;
    if (line.fenced || !std::regex_match(line.text, heading, kHeading)) continue;
    const std::string slug = Slug(heading[1]);
    const int repeats = seen[slug]++;
    anchors.insert(repeats == 0 ? slug : slug + "-" + std::to_string(repeats));
  }
  return anchors;
}

std::vector<MarkdownLink> Links(const std::string& markdown) {
  std::string prose;
  for (const Line& line : Lines(markdown)) prose += (line.fenced ? "" : line.text) + "\n";
  prose = WithoutCodeSpans(prose);
  static const std::regex kLink(R"(!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\))");
  std::vector<MarkdownLink> links;
  for (auto it = std::sregex_iterator(prose.begin(), prose.end(), kLink); it != std::sregex_iterator(); ++it) {
    const auto offset = static_cast<std::size_t>(it->position(0));
    const int line =
        1 + static_cast<int>(std::count(prose.begin(), prose.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
    links.push_back({line, (*it)[1]});
  }
  return links;
}

std::vector<ShellCommand> ShellCommands(const std::string& markdown) {
  static const std::regex kPlaceholder(R"(<([A-Za-z][A-Za-z0-9_-]*)>)");
  std::vector<ShellCommand> commands;
  std::vector<std::string> heredoc;  // delimiters still to be met, in order
  std::string logical;
  int start = 0;
  for (const Line& line : Lines(markdown)) {
    if (!IsShell(line.language)) {
      logical.clear();
      heredoc.clear();
      continue;
    }
    if (!heredoc.empty()) {
      if (line.text == heredoc.front()) heredoc.erase(heredoc.begin());
      continue;
    }
    if (logical.empty()) start = line.number;
    std::string text = line.text;
    if (!text.empty() && text.back() == '\\' && !QuotesOpen(logical + text)) {
      logical += text.substr(0, text.size() - 1);
      continue;
    }
    logical += text;
    if (QuotesOpen(logical)) {
      logical += "\n";
      continue;
    }
    const std::string filled = std::regex_replace(logical, kPlaceholder, "$1");
    logical.clear();
    for (std::vector<std::string>& words : SplitCommands(filled, heredoc)) {
      DropPrefixes(words);
      if (!words.empty()) commands.push_back({start, std::move(words)});
    }
  }
  return commands;
}

}  // namespace valvemap::testing
