#include "io/milp_formats.hpp"

#include <cctype>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "io/qubo_formats.hpp"
#include "io/text.hpp"
#include "util/errors.hpp"

namespace agvroute {

using namespace io_text;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Variables by name, created on first use, so both readers keep the file's order.
class VariableTable {
 public:
  explicit VariableTable(LinearModel& model) : model_(model) {}
  int get(const std::string& name) {
    auto [it, fresh] = index_.emplace(name, static_cast<int>(model_.variables.size()));
    if (fresh) model_.variables.push_back({name});
    return it->second;
  }
  int find(const std::string& name) const {
    auto it = index_.find(name);
    return it == index_.end() ? -1 : it->second;
  }

 private:
  LinearModel& model_;
  std::map<std::string, int> index_;
};

void make_binary(LinearVariable& v) {
  v.integer = true;
  v.lower = 0;
  v.upper = 1;
}

std::string number_text(double value) {
  if (std::isinf(value)) return value > 0 ? "1e30" : "-1e30";
  return fmt::format("{}", value);
}

// ---------------------------------------------------------------- LP tokens
struct Token {
  enum Kind { kName, kNumber, kSign, kColon, kSense } kind;
  std::string text;
  double value = 0;
  int line = 0;
};

bool is_name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_.[]{}#$%&~@^!'\"?|").find(c) != std::string_view::npos;
}

std::vector<Token> tokenize_lp_line(const std::string& text, int line, const std::string& source) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (is_name_start(c)) {
      std::size_t j = i;
      while (j < text.size() && is_name_char(text[j])) ++j;
      tokens.push_back({Token::kName, text.substr(i, j - i), 0, line});
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      std::size_t j = i;
      while (j < text.size() && (std::isdigit(static_cast<unsigned char>(text[j])) || text[j] == '.')) ++j;
      if (j < text.size() && (text[j] == 'e' || text[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < text.size() && (text[k] == '+' || text[k] == '-')) ++k;
        if (k < text.size() && std::isdigit(static_cast<unsigned char>(text[k]))) {
          j = k;
          while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
        }
      }
      const auto value = parse_double(text.substr(i, j - i));
      if (!value) fail_input(at_line(source, line), "bad number \"" + text.substr(i, j - i) + "\"");
      tokens.push_back({Token::kNumber, text.substr(i, j - i), *value, line});
      i = j;
    } else if (c == '+' || c == '-') {
      tokens.push_back({Token::kSign, std::string(1, c), 0, line});
      ++i;
    } else if (c == ':') {
      tokens.push_back({Token::kColon, ":", 0, line});
      ++i;
    } else if (c == '<' || c == '>' || c == '=') {
      std::size_t j = i + 1;
      if (j < text.size() && (text[j] == '=' || text[j] == '<' || text[j] == '>')) ++j;
      const std::string op = text.substr(i, j - i);
      const char sense = op.find('<') != std::string::npos ? 'L' : op.find('>') != std::string::npos ? 'G' : 'E';
      tokens.push_back({Token::kSense, std::string(1, sense), 0, line});
      i = j;
    } else {
      fail_input(at_line(source, line), fmt::format("unexpected character '{}'", c));
    }
  }
  return tokens;
}

class LpParser {
 public:
  LpParser(std::vector<Token> tokens, LinearModel& model, VariableTable& table, const std::string& source)
      : tokens_(std::move(tokens)), model_(model), table_(table), source_(source) {}

  void objective() {
    skip_label();
    for (const auto& [var, coef] : expression(false)) model_.variables[var].objective += coef;
    if (!done()) fail(peek(), "unexpected \"" + peek().text + "\" in the objective");
  }

  void constraints() {
    while (!done()) {
      LinearRow row;
      const int line = peek().line;
      row.name = skip_label();
      if (row.name.empty()) row.name = fmt::format("R{}", model_.rows.size() + 1);
      row.terms = expression(true);
      if (done() || peek().kind != Token::kSense) fail_at(line, "constraint \"" + row.name + "\" has no <=, >= or =");
      row.sense = next().text[0];
      row.rhs = signed_number("right-hand side of \"" + row.name + "\"");
      model_.rows.push_back(std::move(row));
    }
  }

 private:
  bool done() const { return at_ >= tokens_.size(); }
  const Token& peek() const { return tokens_[at_]; }
  const Token& next() { return tokens_[at_++]; }
  [[noreturn]] void fail(const Token& t, const std::string& what) { fail_at(t.line, what); }
  [[noreturn]] void fail_at(int line, const std::string& what) { fail_input(at_line(source_, line), what); }

  std::string skip_label() {
    if (at_ + 1 < tokens_.size() && tokens_[at_].kind == Token::kName && tokens_[at_ + 1].kind == Token::kColon) {
      at_ += 2;
      return tokens_[at_ - 2].text;
    }
    return "";
  }

  double signed_number(const std::string& what) {
    double sign = 1;
    while (!done() && peek().kind == Token::kSign) sign *= next().text == "-" ? -1 : 1;
    if (done() || peek().kind != Token::kNumber) fail_at(done() ? tokens_.back().line : peek().line, what + " must be a number");
    return sign * next().value;
  }

  // Terms up to a sense (constraints) or the end of the section (objective).
  std::vector<std::pair<int, double>> expression(bool stop_at_sense) {
    std::vector<std::pair<int, double>> terms;
    while (!done()) {
      if (peek().kind == Token::kSense && stop_at_sense) break;
      const Token& first = peek();
      double coef = 1;
      bool signed_term = false;
      while (!done() && peek().kind == Token::kSign) {
        coef *= next().text == "-" ? -1 : 1;
        signed_term = true;
      }
      if (!signed_term && !terms.empty()) fail(first, "expected + or - before \"" + first.text + "\"");
      if (!done() && peek().kind == Token::kNumber) coef *= next().value;
      if (done() || peek().kind != Token::kName) fail(done() ? first : peek(), "expected a variable name");
      terms.emplace_back(table_.get(next().text), coef);
      if (!stop_at_sense && !done() && peek().kind == Token::kColon) fail(peek(), "unexpected ':'");
    }
    return terms;
  }

  std::vector<Token> tokens_;
  std::size_t at_ = 0;
  LinearModel& model_;
  VariableTable& table_;
  const std::string& source_;
};

void parse_lp_bound(const std::vector<Token>& t, LinearModel& model, VariableTable& table, const std::string& where) {
  auto value = [&](std::size_t& k) {
    double sign = 1;
    while (k < t.size() && t[k].kind == Token::kSign) sign *= t[k++].text == "-" ? -1 : 1;
    if (k < t.size() && t[k].kind == Token::kName && lower(t[k].text).rfind("inf", 0) == 0) return ++k, sign * kInfinity;
    if (k >= t.size() || t[k].kind != Token::kNumber) fail_input(where, "expected a number in the bound");
    return sign * t[k++].value;
  };
  std::size_t k = 0;
  if (t.size() == 2 && t[0].kind == Token::kName && lower(t[1].text) == "free") {
    LinearVariable& v = model.variables[table.get(t[0].text)];
    v.lower = -kInfinity;
    v.upper = kInfinity;
    return;
  }
  if (!t.empty() && t[0].kind == Token::kName) {  // x <= u, x >= l, x = f
    LinearVariable& v = model.variables[table.get(t[0].text)];
    k = 1;
    if (k >= t.size() || t[k].kind != Token::kSense) fail_input(where, "expected <=, >= or = after the variable");
    const char sense = t[k++].text[0];
    const double b = value(k);
    if (sense == 'L') v.upper = b;
    if (sense == 'G') v.lower = b;
    if (sense == 'E') v.lower = v.upper = b;
  } else {  // l <= x <= u
    const double l = value(k);
    if (k + 1 >= t.size() || t[k].kind != Token::kSense || t[k].text != "L" || t[k + 1].kind != Token::kName)
      fail_input(where, "expected \"lower <= variable <= upper\"");
    LinearVariable& v = model.variables[table.get(t[k + 1].text)];
    k += 2;
    v.lower = l;
    if (k < t.size()) {
      if (t[k].kind != Token::kSense || t[k].text != "L") fail_input(where, "expected <= upper");
      ++k;
      v.upper = value(k);
    }
  }
  if (k != t.size()) fail_input(where, "unexpected text after the bound");
}

}  // namespace

LinearModel milp_model(const RoutingProblem& problem) {
  LinearModel model;
  model.name = "agvroute";
  for (const std::string& label : variable_labels(problem)) {
    model.variables.push_back({label});
    make_binary(model.variables.back());
  }
  for (int v = 0; v < problem.num_vars(); ++v) model.variables[v].objective = problem.cost[v];
  for (int i = 0; i < problem.num_agvs(); ++i) {
    LinearRow row{fmt::format("one_route_{}", problem.agv_ids[i]), {}, 'E', 1};
    for (int v = problem.group_begin[i]; v < problem.group_begin[i + 1]; ++v) row.terms.emplace_back(v, 1);
    model.rows.push_back(std::move(row));
  }
  int row_number = 0;
  for (const auto& claim : problem.claim_rows) {
    const bool two_agvs = problem.spans_agvs(claim);
    if (!two_agvs) continue;  // implied by the AGV's one-route row, as in to_lp
    LinearRow row{fmt::format("claim_{}", row_number++), {}, 'L', 1};
    for (int v : claim) row.terms.emplace_back(v, 1);
    model.rows.push_back(std::move(row));
  }
  return model;
}

std::string write_mps(const LinearModel& model) {
  std::vector<std::vector<std::pair<int, double>>> columns(model.variables.size());
  for (std::size_t r = 0; r < model.rows.size(); ++r)
    for (const auto& [var, coef] : model.rows[r].terms) columns[var].emplace_back(static_cast<int>(r), coef);

  std::string out = "* agvroute MILP, free MPS; minimisation\n";
  out += "NAME " + (model.name.empty() ? std::string("agvroute") : model.name) + "\n";
  out += "ROWS\n N  obj\n";
  for (const LinearRow& row : model.rows) out += fmt::format(" {}  {}\n", row.sense, row.name);
  out += "COLUMNS\n";
  bool in_integers = false;
  int marker = 0;
  for (std::size_t v = 0; v < model.variables.size(); ++v) {
    const LinearVariable& var = model.variables[v];
    if (var.integer != in_integers) {
      out += fmt::format("    MARKER{}  'MARKER'  '{}'\n", marker++, var.integer ? "INTORG" : "INTEND");
      in_integers = var.integer;
    }
    out += fmt::format("    {}  obj  {}\n", var.name, number_text(var.objective));
    for (const auto& [row, coef] : columns[v])
      out += fmt::format("    {}  {}  {}\n", var.name, model.rows[row].name, number_text(coef));
  }
  if (in_integers) out += fmt::format("    MARKER{}  'MARKER'  'INTEND'\n", marker);
  out += "RHS\n";
  for (const LinearRow& row : model.rows)
    if (row.rhs != 0) out += fmt::format("    RHS  {}  {}\n", row.name, number_text(row.rhs));
  out += "BOUNDS\n";
  for (const LinearVariable& var : model.variables) {
    if (var.integer && var.lower == 0 && var.upper == 1) {
      out += fmt::format(" BV BND  {}\n", var.name);
      continue;
    }
    if (var.lower == -kInfinity && var.upper == kInfinity) {
      out += fmt::format(" FR BND  {}\n", var.name);
      continue;
    }
    if (var.lower == var.upper) {
      out += fmt::format(" FX BND  {}  {}\n", var.name, number_text(var.lower));
      continue;
    }
    if (var.lower == -kInfinity) out += fmt::format(" MI BND  {}\n", var.name);
    else if (var.lower != 0) out += fmt::format(" LO BND  {}  {}\n", var.name, number_text(var.lower));
    if (var.upper != kInfinity) out += fmt::format(" UP BND  {}  {}\n", var.name, number_text(var.upper));
  }
  out += "ENDATA\n";
  return out;
}

LinearModel read_mps(const std::string& text, const std::string& source) {
  LinearModel model;
  VariableTable table(model);
  std::map<std::string, int> row_index;
  std::string objective_row;
  std::string section;
  bool integer_block = false, ended = false, minimise_next = false;
  auto number = [&](const std::string& s, const std::string& where) {
    const auto v = parse_double(s);
    if (!v) fail_input(where, "\"" + s + "\" is not a number");
    return *v;
  };
  auto row_of = [&](const std::string& name, const std::string& where) -> int {
    if (name == objective_row) return -1;
    auto it = row_index.find(name);
    if (it == row_index.end()) fail_input(where, "unknown row \"" + name + "\"");
    return it->second;
  };
  for (const Line& line : split_lines(text)) {
    const std::string where = at_line(source, line.number);
    if (trim(line.text).empty() || line.text.front() == '*') continue;
    const auto f = fields(line.text);
    if (ended) fail_input(where, "text after ENDATA");
    if (!std::isspace(static_cast<unsigned char>(line.text.front()))) {  // a section header
      section = f[0];
      if (section == "NAME") {
        if (f.size() > 1) model.name = f[1];
      } else if (section == "OBJSENSE") {
        if (f.size() > 1 && f[1] != "MIN" && f[1] != "MINIMIZE") fail_input(where, "only minimisation is supported");
        minimise_next = f.size() == 1;
      } else if (section == "ENDATA") {
        ended = true;
      } else if (section == "RANGES") {
        fail_input(where, "RANGES are not supported");
      } else if (section != "ROWS" && section != "COLUMNS" && section != "RHS" && section != "BOUNDS") {
        fail_input(where, "unknown section \"" + section + "\"");
      }
      continue;
    }
    if (minimise_next) {
      if (f[0] != "MIN" && f[0] != "MINIMIZE") fail_input(where, "only minimisation is supported");
      minimise_next = false;
      continue;
    }
    if (section == "ROWS") {
      if (f.size() != 2 || f[0].size() != 1 || std::string_view("NELG").find(f[0][0]) == std::string_view::npos)
        fail_input(where, "expected \"N|E|L|G rowname\"");
      if (f[0] == "N") {
        if (objective_row.empty()) objective_row = f[1];
        continue;  // further free rows carry no constraint
      }
      if (!row_index.emplace(f[1], static_cast<int>(model.rows.size())).second)
        fail_input(where, "duplicate row \"" + f[1] + "\"");
      model.rows.push_back({f[1], {}, f[0][0], 0});
    } else if (section == "COLUMNS") {
      if (f.size() == 3 && f[1] == "'MARKER'") {
        if (f[2] == "'INTORG'") integer_block = true;
        else if (f[2] == "'INTEND'") integer_block = false;
        else fail_input(where, "unknown marker " + f[2]);
        continue;
      }
      if (f.size() != 3 && f.size() != 5) fail_input(where, "expected \"column row value [row value]\"");
      const int var = table.get(f[0]);
      if (integer_block) model.variables[var].integer = true;
      for (std::size_t k = 1; k + 1 < f.size(); k += 2) {
        const double value = number(f[k + 1], where);
        const int row = row_of(f[k], where);
        if (row < 0) model.variables[var].objective += value;
        else model.rows[row].terms.emplace_back(var, value);
      }
    } else if (section == "RHS") {
      const std::size_t first = f.size() % 2;  // a set name is optional in free MPS
      if (f.size() < 2) fail_input(where, "expected \"[set] row value\"");
      for (std::size_t k = first; k + 1 < f.size(); k += 2) {
        const int row = row_of(f[k], where);
        if (row < 0) fail_input(where, "a constant in the objective is not supported");
        model.rows[row].rhs = number(f[k + 1], where);
      }
    } else if (section == "BOUNDS") {
      const std::string type = f[0];
      const bool takes_value = type == "UP" || type == "LO" || type == "FX" || type == "LI" || type == "UI";
      std::size_t at = 1;
      if (f.size() == (takes_value ? 4u : 3u) || (type == "BV" && f.size() == 4)) at = 2;  // set name given
      if (at >= f.size()) fail_input(where, "expected \"TYPE [set] column [value]\"");
      const int var = table.find(f[at]);
      if (var < 0) fail_input(where, "unknown column \"" + f[at] + "\"");
      LinearVariable& v = model.variables[var];
      if (takes_value && at + 1 >= f.size()) fail_input(where, type + " needs a value");
      const double value = takes_value ? number(f[at + 1], where) : 0;
      if (type == "UP") v.upper = value;
      else if (type == "LO") v.lower = value;
      else if (type == "FX") v.lower = v.upper = value;
      else if (type == "FR") v.lower = -kInfinity, v.upper = kInfinity;
      else if (type == "MI") v.lower = -kInfinity;
      else if (type == "PL") v.upper = kInfinity;
      else if (type == "BV") make_binary(v);
      else if (type == "LI") v.integer = true, v.lower = value;
      else if (type == "UI") v.integer = true, v.upper = value;
      else fail_input(where, "unknown bound type \"" + type + "\"");
    } else {
      fail_input(where, "data outside a section");
    }
  }
  if (!ended) fail_input(source, "missing ENDATA (file cut short?)");
  if (objective_row.empty()) fail_input(source, "no objective (N) row");
  return model;
}

LinearModel read_lp(const std::string& text, const std::string& source) {
  LinearModel model;
  VariableTable table(model);
  enum class Section { kNone, kObjective, kConstraints, kBounds, kBinaries, kGenerals, kEnd } section = Section::kNone;
  std::vector<Token> objective_tokens, constraint_tokens;
  bool saw_objective = false;
  // The objective and the rows are parsed when their section ends, so that variables are
  // numbered in the order the file first uses them.
  auto change_section = [&](Section next) {
    if (section == Section::kObjective) LpParser(std::move(objective_tokens), model, table, source).objective();
    if (section == Section::kConstraints) LpParser(std::move(constraint_tokens), model, table, source).constraints();
    objective_tokens.clear();
    constraint_tokens.clear();
    section = next;
  };
  for (const Line& line : split_lines(text)) {
    std::string content = line.text.substr(0, line.text.find('\\'));
    const std::string keyword = lower(trim(content));
    const std::string where = at_line(source, line.number);
    if (keyword.empty()) continue;
    if (section == Section::kEnd) fail_input(where, "text after End");
    if (keyword == "minimize" || keyword == "minimise" || keyword == "minimum" || keyword == "min") {
      change_section(Section::kObjective);
      saw_objective = true;
      continue;
    }
    if (keyword == "maximize" || keyword == "maximise" || keyword == "maximum" || keyword == "max")
      fail_input(where, "only minimisation is supported");
    if (keyword == "subject to" || keyword == "such that" || keyword == "st" || keyword == "s.t.") {
      change_section(Section::kConstraints);
      continue;
    }
    if (keyword == "bounds" || keyword == "bound") {
      change_section(Section::kBounds);
      continue;
    }
    if (keyword == "binaries" || keyword == "binary" || keyword == "bin") {
      change_section(Section::kBinaries);
      continue;
    }
    if (keyword == "generals" || keyword == "general" || keyword == "gen") {
      change_section(Section::kGenerals);
      continue;
    }
    if (keyword == "end") {
      change_section(Section::kEnd);
      continue;
    }
    std::vector<Token> tokens = tokenize_lp_line(content, line.number, source);
    switch (section) {
      case Section::kNone:
        fail_input(where, "expected \"Minimize\" first");
      case Section::kObjective:
        objective_tokens.insert(objective_tokens.end(), tokens.begin(), tokens.end());
        break;
      case Section::kConstraints:
        constraint_tokens.insert(constraint_tokens.end(), tokens.begin(), tokens.end());
        break;
      case Section::kBounds:
        parse_lp_bound(tokens, model, table, where);
        break;
      case Section::kBinaries:
      case Section::kGenerals:
        for (const Token& t : tokens) {
          if (t.kind != Token::kName) fail_input(where, "expected variable names, got \"" + t.text + "\"");
          LinearVariable& v = model.variables[table.get(t.text)];
          if (section == Section::kBinaries) make_binary(v);
          else v.integer = true;
        }
        break;
      case Section::kEnd:
        break;
    }
  }
  if (!saw_objective) fail_input(source, "no \"Minimize\" section");
  if (section != Section::kEnd) fail_input(source, "missing \"End\" (file cut short?)");
  return model;
}

}  // namespace agvroute
