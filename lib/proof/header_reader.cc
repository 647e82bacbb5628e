#include "proof/header_reader.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace valvemap::proof {
namespace {

struct Token {
  std::string text;
  long line = 0, column = 0;
};

// Tokens outside comments and preprocessor lines: words (identifiers and numbers, maximal runs of
// [A-Za-z0-9_.] with a leading sign and an exponent's sign) and single punctuation characters.
std::vector<Token> Tokenize(const std::string& s) {
  std::vector<Token> tokens;
  long line = 1, column = 1;
  bool line_start = true;
  const auto advance = [&](std::size_t& i) {
    if (s[i] == '\n') {
      ++line;
      column = 1;
      line_start = true;
    } else {
      ++column;
    }
    ++i;
  };
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      advance(i), advance(i);
      while (i < s.size() && !(s[i] == '*' && i + 1 < s.size() && s[i + 1] == '/')) advance(i);
      if (i < s.size()) advance(i), advance(i);
      continue;
    }
    if ((c == '/' && i + 1 < s.size() && s[i + 1] == '/') || (c == '#' && line_start)) {
      while (i < s.size() && s[i] != '\n') advance(i);
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      advance(i);
      continue;
    }
    line_start = false;
    Token t{std::string(), line, column};
    const auto word = [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.'; };
    if (word(c) || c == '-' || c == '+') {
      t.text += c;
      advance(i);
      const bool numeric = std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
      while (i < s.size()) {
        const char ch = s[i];
        // A sign continues a number only right after its exponent mark (1e-05).
        const bool exponent_sign =
            numeric && (ch == '-' || ch == '+') && (t.text.back() == 'e' || t.text.back() == 'E');
        if (!word(ch) && !exponent_sign) break;
        t.text += ch;
        advance(i);
      }
    } else {
      t.text = std::string(1, c);
      advance(i);
    }
    tokens.push_back(t);
  }
  return tokens;
}

constexpr int kMaxBraceDepth = 16;

// A brace initializer: a number or a list.
struct Node {
  bool list = false;
  double value = 0.0;
  std::vector<Node> items;
  Token at;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, std::string source) : tokens_(std::move(tokens)), source_(std::move(source)) {}

  bool done() const { return next_ >= tokens_.size(); }
  const Token& peek() const { return next_ < tokens_.size() ? tokens_[next_] : end_; }
  Token take() { return next_ < tokens_.size() ? tokens_[next_++] : end_; }

  std::unexpected<Error> Fail(const Token& at, const std::string& expected) const {
    return BadInputAt(source_, at.line, at.column,
                      "expected " + expected + (at.text.empty() ? ", found the end" : ", found \"" + at.text + "\""));
  }

  // A message about a whole initializer starting at `at`.
  std::unexpected<Error> FailAt(const Token& at, const std::string& message) const {
    return BadInputAt(source_, at.line, at.column, message);
  }

  Expected<void> Expect(const std::string& text) {
    const Token t = take();
    if (t.text != text) return Fail(t, "\"" + text + "\"");
    return {};
  }

  // `depth` counts the braces around this initializer: ours nest three deep (vm_metering), and
  // each level is a recursion, so a header of a million '{' is bad input, not a stack overflow.
  Expected<Node> Initializer(int depth = 0) {
    const Token t = take();
    Node n;
    n.at = t;
    if (t.text == "{") {
      if (depth == kMaxBraceDepth) return Fail(t, "at most " + std::to_string(kMaxBraceDepth) + " nested braces");
      n.list = true;
      while (true) {
        Expected<Node> item = Initializer(depth + 1);
        if (!item) return item;
        n.items.push_back(*item);
        const Token sep = take();
        if (sep.text == "}") break;
        if (sep.text != ",") return Fail(sep, "\",\" or \"}\" in an initializer");
        if (peek().text == "}") {  // trailing comma
          take();
          break;
        }
      }
      return n;
    }
    char* end = nullptr;
    const double v = std::strtod(t.text.c_str(), &end);
    if (t.text.empty() || end != t.text.c_str() + t.text.size() || !std::isfinite(v)) {
      return Fail(t, "a finite number or \"{\"");
    }
    n.value = v;
    return n;
  }

 private:
  std::vector<Token> tokens_;
  std::string source_;
  std::size_t next_ = 0;
  Token end_{};
};

void Flatten(const Node& n, std::vector<double>& out) {
  if (!n.list) {
    out.push_back(n.value);
    return;
  }
  for (const Node& item : n.items) Flatten(item, out);
}

struct Declaration {
  std::string type;
  Node init;
};

Expected<std::vector<double>> Numbers(const Parser& p, const Declaration& d, std::size_t count) {
  std::vector<double> values;
  Flatten(d.init, values);
  if (values.size() != count) {
    return p.FailAt(d.init.at, "expected " + std::to_string(count) + " numbers in the " + d.type +
                                   " initializer, found " + std::to_string(values.size()));
  }
  return values;
}

vm_valve_map MapFrom(const double* v) {
  vm_valve_map m{};
  for (int i = 0; i < 6; ++i) m.c[i] = v[i];
  m.spool_min_m = v[6];
  m.spool_max_m = v[7];
  m.domain = {v[8], v[9], v[10], v[11], v[12], v[13]};
  return m;
}

}  // namespace

Expected<RuntimeParameters> ParseExportedHeader(const std::string& text, const std::string& source) {
  Parser p(Tokenize(text), source);
  std::map<std::string, Declaration> declarations;  // by the name's suffix after the prefix
  while (!p.done()) {
    const Token t = p.take();
    if (t.text != "static") continue;  // only the declarations carry values
    if (Expected<void> ok = p.Expect("const"); !ok) return std::unexpected(ok.error());
    const Token type = p.take();
    const Token name = p.take();
    if (Expected<void> ok = p.Expect("="); !ok) return std::unexpected(ok.error());
    Expected<Node> init = p.Initializer();
    if (!init) return std::unexpected(init.error());
    if (Expected<void> ok = p.Expect(";"); !ok) return std::unexpected(ok.error());
    for (const char* suffix : {"_map", "_metering", "_first_order_inverse", "_zone", "_zone_meter_out",
                               "_spool_controller", "_preview_s", "_reversal_lead_s", "_arm"}) {
      const std::string s = suffix;
      if (name.text.size() > s.size() && name.text.compare(name.text.size() - s.size(), s.size(), s) == 0) {
        declarations[s] = {type.text, *init};
      }
    }
  }
  const auto find = [&](const std::string& suffix, const std::string& type) -> Expected<const Declaration*> {
    const auto it = declarations.find(suffix);
    if (it == declarations.end()) return nullptr;
    if (it->second.type != type) {
      return p.FailAt(it->second.init.at,
                      "expected type " + type + " for <prefix>" + suffix + ", found " + it->second.type);
    }
    return &it->second;
  };
  RuntimeParameters r;
  Expected<const Declaration*> map = find("_map", "vm_valve_map");
  if (!map) return std::unexpected(map.error());
  Expected<const Declaration*> metering = find("_metering", "vm_metering");
  if (!metering) return std::unexpected(metering.error());
  const auto missing = [&] {
    return BadInput(source +
                    ": expected the declarations <prefix>_map and <prefix>_metering (a valvemap export header)");
  };
  if (!*map) return missing();
  Expected<std::vector<double>> v = Numbers(p, **map, 14);
  if (!v) return std::unexpected(v.error());
  r.map = MapFrom(v->data());
  r.monotone_branch_cut = r.map.spool_min_m > 0.0 || r.map.spool_max_m < r.map.domain.x_max_m;
  if (!*metering) return missing();
  if (v = Numbers(p, **metering, 29); !v) return std::unexpected(v.error());
  r.metering.meter_in = MapFrom(v->data());
  r.metering.meter_out = MapFrom(v->data() + 14);
  r.metering.meter_out_bias_m = (*v)[28];
  Expected<const Declaration*> first = find("_first_order_inverse", "vm_first_order_inverse_params");
  if (!first) return std::unexpected(first.error());
  if (*first) {
    if (v = Numbers(p, **first, 2); !v) return std::unexpected(v.error());
    r.first_order = {(*v)[0], (*v)[1]};
  }
  Expected<const Declaration*> controller = find("_spool_controller", "vm_spool_controller");
  if (!controller) return std::unexpected(controller.error());
  if (*controller) {
    if (v = Numbers(p, **controller, 14); !v) return std::unexpected(v.error());
    const std::vector<double>& c = *v;
    vm_spool_controller s{};
    s.a[0][0] = c[0], s.a[0][1] = c[1], s.a[1][0] = c[2], s.a[1][1] = c[3];
    s.b[0] = c[4], s.b[1] = c[5], s.c[0] = c[6], s.c[1] = c[7];
    s.proportional_V_per_m = c[8];
    s.integral_V_per_m_s = c[9];
    s.period_s = c[10];
    s.voltage_min_V = c[11];
    s.voltage_max_V = c[12];
    s.command_limit_m = c[13];
    r.spool_controller = s;
  }
  Expected<const Declaration*> arm = find("_arm", "vm_arm");
  if (!arm) return std::unexpected(arm.error());
  if (*arm) {
    if (v = Numbers(p, **arm, 6); !v) return std::unexpected(v.error());
    r.arm = vm_arm{(*v)[0], (*v)[1], (*v)[2], (*v)[3], (*v)[4], (*v)[5]};
  }
  Expected<const Declaration*> preview = find("_preview_s", "vm_real");
  if (!preview) return std::unexpected(preview.error());
  if (*preview) {
    if (v = Numbers(p, **preview, 1); !v) return std::unexpected(v.error());
    r.preview_s = (*v)[0];
  }
  Expected<const Declaration*> lead = find("_reversal_lead_s", "vm_real");
  if (!lead) return std::unexpected(lead.error());
  if (*lead) {
    if (v = Numbers(p, **lead, 1); !v) return std::unexpected(v.error());
    r.reversal_lead_s = (*v)[0];
  }
  // {empty, rings, {starts x 8}, {counts x 8}, {dp...}, {q...}, rect x 4}
  const auto read_zone = [&](const Declaration& declaration) -> Expected<vm_zone> {
    const Node& z = declaration.init;
    const auto bad = [&](const std::string& what) {
      return p.FailAt(z.at, "expected " + what + " in the vm_zone initializer");
    };
    if (!z.list || z.items.size() != 10) return bad("10 members");
    // A whole number in [0, max] as the int32_t member it fills (a double beyond int32_t's range
    // would make the conversion undefined).
    const auto whole = [](const Node& n, double max) {
      return !n.list && n.value >= 0.0 && n.value <= max && n.value == std::floor(n.value);
    };
    if (!whole(z.items[0], 1.0)) return bad("empty 0 or 1");
    if (!whole(z.items[1], VM_ZONE_MAX_RINGS)) return bad("0.." + std::to_string(VM_ZONE_MAX_RINGS) + " rings");
    vm_zone out{};
    out.empty = static_cast<int32_t>(z.items[0].value);
    out.ring_total = static_cast<int32_t>(z.items[1].value);
    for (int k = 2; k <= 5; ++k) {
      const std::size_t limit = k < 4 ? VM_ZONE_MAX_RINGS : VM_ZONE_MAX_VERTICES;
      if (!z.items[k].list || z.items[k].items.size() > limit)
        return bad("an array of at most " + std::to_string(limit));
    }
    for (int k = 6; k <= 9; ++k) {
      if (z.items[k].list) return bad("4 rectangle numbers");
    }
    for (int k = 4; k <= 5; ++k) {
      for (const Node& n : z.items[k].items) {
        if (n.list) return bad("vertex numbers");
      }
    }
    for (int k = 2; k <= 3; ++k) {
      for (const Node& n : z.items[k].items) {
        if (!whole(n, VM_ZONE_MAX_VERTICES))
          return bad("ring starts and counts 0.." + std::to_string(VM_ZONE_MAX_VERTICES));
      }
    }
    for (std::size_t i = 0; i < z.items[2].items.size(); ++i)
      out.ring_start[i] = static_cast<int32_t>(z.items[2].items[i].value);
    for (std::size_t i = 0; i < z.items[3].items.size(); ++i)
      out.ring_count[i] = static_cast<int32_t>(z.items[3].items[i].value);
    for (std::size_t i = 0; i < z.items[4].items.size(); ++i) out.dp_Pa[i] = z.items[4].items[i].value;
    for (std::size_t i = 0; i < z.items[5].items.size(); ++i) out.q_m3_per_s[i] = z.items[5].items[i].value;
    out.rect_dp_min_Pa = z.items[6].value;
    out.rect_dp_max_Pa = z.items[7].value;
    out.rect_q_min_m3_per_s = z.items[8].value;
    out.rect_q_max_m3_per_s = z.items[9].value;
    return out;
  };
  for (const auto& [suffix, slot] : {std::pair{"_zone", &r.zone}, std::pair{"_zone_meter_out", &r.zone_meter_out}}) {
    Expected<const Declaration*> zone = find(suffix, "vm_zone");
    if (!zone) return std::unexpected(zone.error());
    if (!*zone) continue;
    Expected<vm_zone> read = read_zone(**zone);
    if (!read) return std::unexpected(read.error());
    *slot = *read;
  }
  return r;
}

Expected<RuntimeParameters> ReadExportedHeader(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return BadInput(path + ": cannot read the header");
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  return ParseExportedHeader(text, path);
}

}  // namespace valvemap::proof
