// @brief User PTF files: @param/@march declarations, the termination guard, parameter slots and macros.
#include "ptf/ptf_source.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "common/parse.hpp"
#include "common/read_file.hpp"

namespace wifixr::ptf {
namespace {

std::string where(const std::string& file, int line) {
  return file + ":" + std::to_string(line);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool parse_float(const std::string& text, float& out) {
  const auto v = parse_number<float>(trim(text));
  if (v) out = *v;
  return v.ok();
}

// Comments replaced by spaces (newlines kept), so the guard sees code with the user's line numbers.
std::string strip_comments(const std::string& s) {
  std::string out = s;
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    if (out[i] == '/' && out[i + 1] == '/') {
      while (i < out.size() && out[i] != '\n') out[i++] = ' ';
    } else if (out[i] == '/' && out[i + 1] == '*') {
      out[i] = out[i + 1] = ' ';
      for (i += 2; i < out.size() && !(out[i] == '*' && i + 1 < out.size() && out[i + 1] == '/'); ++i)
        if (out[i] != '\n') out[i] = ' ';
      if (i + 1 < out.size()) out[i] = out[i + 1] = ' ';
    }
  }
  return out;
}

int line_of(const std::string& s, std::size_t pos) {
  return 1 + int(std::count(s.begin(), s.begin() + std::ptrdiff_t(std::min(pos, s.size())), '\n'));
}

// Index one past the bracket matching s[open] ('(' or '{'), or npos.
std::size_t match_bracket(const std::string& s, std::size_t open) {
  const char o = s[open], c = o == '(' ? ')' : '}';
  int depth = 0;
  for (std::size_t i = open; i < s.size(); ++i) {
    if (s[i] == o) ++depth;
    if (s[i] == c && --depth == 0) return i + 1;
  }
  return std::string::npos;
}

const char* kLoopRule =
    "loops must read `for (int i = A; i < N; ++i)` with N an integer literal <= 1024 or "
    "PTF_MAX_NETWORKS / PTF_MAX_CHANNELS, so every PTF terminates";

Status check_loops(const std::string& file, const std::string& text) {
  const std::string code = strip_comments(text);
  static const std::regex unbounded(R"(\b(while|do)\b)");
  std::smatch m;
  if (std::regex_search(code, m, unbounded))
    return fail(where(file, line_of(code, std::size_t(m.position(0)))),
                "`" + m.str(1) + "` loops are not allowed; " + kLoopRule);
  static const std::regex for_kw(R"(\bfor\s*\()");
  static const std::regex header(
      R"(^\s*int\s+(\w+)\s*=\s*[^;]+;\s*(\w+)\s*(<|<=)\s*(\w+)\s*;\s*(?:\+\+\s*(\w+)|(\w+)\s*\+\+|(\w+)\s*\+=\s*1)\s*$)");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), for_kw); it != std::sregex_iterator(); ++it) {
    const std::size_t open = std::size_t(it->position(0) + it->length(0) - 1);
    const int line = line_of(code, open);
    const std::size_t close = match_bracket(code, open);
    if (close == std::string::npos) return fail(where(file, line), "unbalanced `for (`");
    const std::string head = code.substr(open + 1, close - open - 2);
    std::smatch h;
    if (!std::regex_match(head, h, header))
      return fail(where(file, line), std::string("unbounded loop: ") + kLoopRule);
    const std::string var = h.str(1);
    const std::string inc = h[5].matched ? h.str(5) : h[6].matched ? h.str(6) : h.str(7);
    if (h.str(2) != var || inc != var)
      return fail(where(file, line),
                  "the loop condition and increment must use the loop variable `" + var + "`");
    const std::string bound = h.str(4);
    if (bound != "PTF_MAX_NETWORKS" && bound != "PTF_MAX_CHANNELS") {
      const bool digits = !bound.empty() && std::all_of(bound.begin(), bound.end(), ::isdigit);
      if (!digits || bound.size() > 5 || parse_number<int>(bound).value() > kMaxForBound)
        return fail(where(file, line), "loop bound `" + bound + "` is not allowed; " + kLoopRule);
    }
    // The body: a braced block or one statement.
    std::size_t b = code.find_first_not_of(" \t\r\n", close);
    std::size_t e =
        b == std::string::npos ? b : (code[b] == '{' ? match_bracket(code, b) : code.find(';', b));
    if (b == std::string::npos || e == std::string::npos)
      return fail(where(file, line), "`for` without a body");
    const std::string body = code.substr(b, e - b);
    const std::regex assign("(\\b" + var + "\\s*(=[^=]|\\+=|-=|\\*=|/=|\\+\\+|--))|((\\+\\+|--)\\s*" + var +
                            "\\b)");
    std::smatch a;
    if (std::regex_search(body, a, assign))
      return fail(where(file, line_of(code, b + std::size_t(a.position(0)))),
                  "the loop variable `" + var + "` is assigned inside its loop; " + kLoopRule);
  }
  return Ok{};
}

}  // namespace

std::string guard_loops(const std::string& text) {
  const std::string code = strip_comments(text);  // same length and offsets as `text`
  static const std::regex for_kw(R"(\bfor\s*\()");
  std::vector<std::pair<std::size_t, std::size_t>> conditions;  // [begin, end) in `text`
  for (auto it = std::sregex_iterator(code.begin(), code.end(), for_kw); it != std::sregex_iterator(); ++it) {
    const std::size_t open = std::size_t(it->position(0) + it->length(0) - 1);
    const std::size_t close = match_bracket(code, open);
    if (close == std::string::npos) continue;  // parse_ptf_source refuses these
    const std::size_t first = code.find(';', open);
    const std::size_t second = first == std::string::npos ? first : code.find(';', first + 1);
    if (second == std::string::npos || second >= close) continue;
    std::size_t begin = first + 1;
    while (begin < second && (code[begin] == ' ' || code[begin] == '\t')) ++begin;
    conditions.emplace_back(begin, second);
  }
  std::string out = text;
  for (auto it = conditions.rbegin(); it != conditions.rend(); ++it) {
    out.insert(it->second, ") && ptf_loop_tick_()");
    out.insert(it->first, "(");
  }
  return out;
}

namespace {

const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names = {
      "s",     "ptf",   "vv",      "main",       "true",    "false",     "float",    "int",
      "bool",  "uint",  "vec2",    "vec3",       "vec4",    "ivec2",     "ivec3",    "ivec4",
      "mat3",  "mat4",  "if",      "else",       "for",     "return",    "in",       "out",
      "inout", "const", "uniform", "struct",     "discard", "break",     "continue", "mix",
      "clamp", "min",   "max",     "abs",        "dot",     "normalize", "length",   "pow",
      "exp",   "sqrt",  "step",    "smoothstep", "sin",     "cos"};
  return names;
}

Result<ParamDecl> parse_param_line(const std::string& file, int line, const std::string& rest) {
  static const std::regex decl(R"(^\s*(\w+)\s+(\w+)\s*=\s*(.*?)\s*$)");
  std::smatch m;
  const std::string w = where(file, line);
  if (!std::regex_match(rest, m, decl))
    return fail(w, "expected `@param TYPE NAME = DEFAULT [MIN, MAX]` (TYPE float, int, bool or color)");
  ParamDecl d;
  d.line = line;
  d.name = m.str(2);
  const std::string type = m.str(1), value = m.str(3);
  if (type == "float")
    d.type = ParamType::kFloat;
  else if (type == "int")
    d.type = ParamType::kInt;
  else if (type == "bool")
    d.type = ParamType::kBool;
  else if (type == "color" || type == "colour" || type == "vec3")
    d.type = ParamType::kColor;
  else
    return fail(w, "unknown parameter type `" + type + "` (use float, int, bool or color)");
  static const std::regex ident(R"(^[A-Za-z][A-Za-z0-9_]*$)");
  if (!std::regex_match(d.name, ident) || d.name.rfind("gl_", 0) == 0 ||
      d.name.find("__") != std::string::npos || d.name.rfind("ptf_", 0) == 0 ||
      d.name.rfind("PTF_", 0) == 0 || reserved_names().count(d.name))
    return fail(
        w,
        "`" + d.name +
            "` cannot name a parameter (use a GLSL identifier that is not a keyword, built-in or ptf_ name)");
  if (d.type == ParamType::kFloat || d.type == ParamType::kInt) {
    static const std::regex ranged(R"(^(\S+)\s*\[\s*([^,\]]+?)\s*,\s*([^\]]+?)\s*\]$)");
    std::smatch r;
    if (!std::regex_match(value, r, ranged))
      return fail(w, "`" + d.name + "`: expected `= DEFAULT [MIN, MAX]`, got `" + value + "`");
    if (!parse_float(r.str(2), d.min) || !parse_float(r.str(3), d.max))
      return fail(w, "`" + d.name + "`: range bounds must be numbers");
    if (!(d.min < d.max)) return fail(w, "`" + d.name + "`: range minimum must be below its maximum");
    if (d.type == ParamType::kInt && (d.min != std::floor(d.min) || d.max != std::floor(d.max)))
      return fail(w, "`" + d.name + "`: an int range needs whole numbers");
    auto v = parse_param_value(d, r.str(1));
    if (!v.ok()) return fail(w, v.error().reason);
    d.default_value = *v;
  } else {
    d.min = 0.0f;
    d.max = 1.0f;
    auto v = parse_param_value(d, value);
    if (!v.ok()) return fail(w, v.error().reason);
    d.default_value = *v;
  }
  return d;
}

}  // namespace

const char* param_type_name(ParamType type) {
  switch (type) {
    case ParamType::kFloat:
      return "float";
    case ParamType::kInt:
      return "int";
    case ParamType::kBool:
      return "bool";
    case ParamType::kColor:
      return "color";
  }
  return "?";
}

Result<ParamValue> parse_param_value(const ParamDecl& decl, const std::string& text_in) {
  const std::string text = trim(text_in);
  ParamValue v;
  const std::string who = "`" + decl.name + "`";
  switch (decl.type) {
    case ParamType::kBool:
      if (text == "true" || text == "1")
        v.v.x = 1.0f;
      else if (text == "false" || text == "0")
        v.v.x = 0.0f;
      else
        return fail(decl.name, who + ": expected true or false, got `" + text + "`");
      return v;
    case ParamType::kColor: {
      static const std::regex rgb(R"(^\(?\s*([^,()\s]+)\s*,\s*([^,()\s]+)\s*,\s*([^,()\s]+)\s*\)?$)");
      std::smatch m;
      if (!std::regex_match(text, m, rgb) || !parse_float(m.str(1), v.v.x) || !parse_float(m.str(2), v.v.y) ||
          !parse_float(m.str(3), v.v.z))
        return fail(decl.name,
                    who + ": expected a colour `(r, g, b)` with components in [0, 1], got `" + text + "`");
      break;
    }
    case ParamType::kFloat:
    case ParamType::kInt:
      if (!parse_float(text, v.v.x)) return fail(decl.name, who + ": expected a number, got `" + text + "`");
      if (decl.type == ParamType::kInt && v.v.x != std::floor(v.v.x))
        return fail(decl.name, who + ": expected a whole number, got `" + text + "`");
      break;
  }
  WIFIXR_TRY(check_param_value(decl, v));
  return v;
}

Status check_param_value(const ParamDecl& decl, const ParamValue& value) {
  const auto bad = [&](float x) { return !std::isfinite(x) || x < decl.min || x > decl.max; };
  const std::string range = "[" + format_param_value(decl, {glm::vec3(decl.min)}) + ", " +
                            format_param_value(decl, {glm::vec3(decl.max)}) + "]";
  switch (decl.type) {
    case ParamType::kBool:
      if (value.v.x != 0.0f && value.v.x != 1.0f) return fail(decl.name, "`" + decl.name + "`: not a bool");
      return Ok{};
    case ParamType::kColor:
      if (bad(value.v.x) || bad(value.v.y) || bad(value.v.z))
        return fail(decl.name, "`" + decl.name + "`: colour components must lie in [0, 1]");
      return Ok{};
    case ParamType::kInt:
      if (value.v.x != std::floor(value.v.x))
        return fail(decl.name, "`" + decl.name + "`: not a whole number");
      [[fallthrough]];
    case ParamType::kFloat:
      if (bad(value.v.x))
        return fail(decl.name, "`" + decl.name + "`: " + format_param_value(decl, value) +
                                   " is outside its range " + range);
      return Ok{};
  }
  return Ok{};
}

std::string format_param_value(const ParamDecl& decl, const ParamValue& value) {
  const auto num = [](float x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  switch (decl.type) {
    case ParamType::kBool:
      return value.v.x != 0.0f ? "true" : "false";
    case ParamType::kInt:
      return std::to_string(std::lround(value.v.x));
    case ParamType::kColor:
      return "(" + num(value.v.x) + ", " + num(value.v.y) + ", " + num(value.v.z) + ")";
    case ParamType::kFloat:
      return num(value.v.x);
  }
  return {};
}

Result<PtfSource> parse_ptf_source(std::string file_name, std::string text) {
  PtfSource src;
  src.file_name = std::move(file_name);
  std::istringstream in(text);
  std::string raw;
  int line = 0, next_scalar = 0;
  bool in_doc = true;
  bool saw_march = false;
  std::set<std::string> names;
  static const std::regex at_line(R"(^\s*//\s*@(\w+)\s*(.*)$)");
  while (std::getline(in, raw)) {
    ++line;
    std::smatch m;
    if (std::regex_match(raw, m, at_line)) {
      in_doc = false;
      const std::string kind = m.str(1), rest = m.str(2);
      const std::string w = where(src.file_name, line);
      if (kind == "param") {
        WIFIXR_TRY_ASSIGN(auto d, parse_param_line(src.file_name, line, rest));
        if (!names.insert(d.name).second) return fail(w, "parameter `" + d.name + "` is declared twice");
        if (d.type == ParamType::kColor) next_scalar = (next_scalar + 3) / 4 * 4;
        d.slot = next_scalar;
        next_scalar += d.type == ParamType::kColor ? 4 : 1;
        if (next_scalar > kUserScalars)
          return fail(w, "too many parameters (" + std::to_string(kUserScalars) +
                             " slots: one per float/int/bool, four per colour)");
        src.params.push_back(std::move(d));
      } else if (kind == "march") {
        const std::string v = trim(rest);
        if (saw_march) return fail(w, "`@march` is declared twice");
        saw_march = true;
        if (v == "band")
          src.march = MarchHint::kBand;
        else if (v == "every_sample")
          src.march = MarchHint::kEverySample;
        else
          return fail(w, "`@march` takes `band` or `every_sample`, got `" + v + "`");
      } else {
        return fail(w, "unknown declaration `@" + kind + "` (known: @param, @march)");
      }
      continue;
    }
    const std::string t = trim(raw);
    if (in_doc && t.rfind("//", 0) == 0) {
      const std::string body = trim(t.substr(2));
      if (!body.empty()) src.doc += (src.doc.empty() ? "" : " ") + body;
    } else if (in_doc && !(t.empty() && src.doc.empty())) {
      in_doc = false;
    }
  }
  WIFIXR_TRY(check_loops(src.file_name, text));
  {
    // The loop budget's own names: a PTF that could reset the counter would bypass it.
    static const std::regex budget_names(R"(\bptf_loop_\w*)");
    const std::string code = strip_comments(text);
    std::smatch m;
    if (std::regex_search(code, m, budget_names))
      return fail(where(src.file_name, line_of(code, std::size_t(m.position(0)))),
                  "`" + m.str(0) + "`: names starting with ptf_loop_ are reserved for the loop budget");
  }
  static const std::regex entry(R"(\bPtfOutput\s+ptf_user\s*\(\s*PtfSample\s+\w+\s*\))");
  if (!std::regex_search(strip_comments(text), entry))
    return fail(src.file_name, "no `PtfOutput ptf_user(PtfSample s)` function (the PTF's entry point)");
  src.text = std::move(text);
  return src;
}

Result<PtfSource> load_ptf_source(const std::string& path) {
  WIFIXR_TRY_ASSIGN(auto text, read_file(path, "PTF file"));
  return parse_ptf_source(path, std::move(text));
}

void write_user_params(PtfParams& params, const std::vector<ParamDecl>& decls,
                       const std::vector<ParamValue>& values) {
  float* user = &params.user[0].x;
  for (std::size_t i = 0; i < decls.size() && i < values.size(); ++i) {
    const int slot = decls[i].slot;
    user[slot] = values[i].v.x;
    if (decls[i].type == ParamType::kColor) {
      user[slot + 1] = values[i].v.y;
      user[slot + 2] = values[i].v.z;
    }
  }
}

std::string param_prelude(const std::vector<ParamDecl>& decls) {
  static const char* comp = "xyzw";
  std::string globals, loads;
  for (const auto& d : decls) {
    const std::string at = "ptf.user[" + std::to_string(d.slot / 4) + "]";
    const std::string c = at + "." + std::string(1, comp[d.slot % 4]);
    switch (d.type) {
      case ParamType::kFloat:
        globals += "float " + d.name + ";\n";
        loads += "  " + d.name + " = " + c + ";\n";
        break;
      case ParamType::kInt:
        globals += "int " + d.name + ";\n";
        loads += "  " + d.name + " = int(" + c + ");\n";
        break;
      case ParamType::kBool:
        globals += "bool " + d.name + ";\n";
        loads += "  " + d.name + " = " + c + " != 0.0;\n";
        break;
      case ParamType::kColor:
        globals += "vec3 " + d.name + ";\n";
        loads += "  " + d.name + " = " + at + ".xyz;\n";
        break;
    }
  }
  // The loop budget (guard_loops): a global initialiser runs once per fragment invocation.
  const std::string budget =
      "int ptf_loop_budget_ = " + std::to_string(kLoopBudget) +
      ";\nbool ptf_loop_tick_() {\n  ptf_loop_budget_ -= 1;\n  return ptf_loop_budget_ >= 0;\n}\n";
  return budget + globals + "void ptf_load_user_params() {\n" + loads + "}\n";
}

}  // namespace wifixr::ptf
