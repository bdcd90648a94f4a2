// The surface text format (see polysurf_parse.hpp): a line-oriented lexer and a
// recursive-descent parser of polynomial expressions with exact rational coefficients.
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/warnings.hpp>

#include <flint/fmpz_vec.h>

#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>

namespace jetridge::polysurf {

ParseError::ParseError(const std::string& src, int ln, int col, const std::string& msg)
    : std::runtime_error(src + ":" + std::to_string(ln) + ":" + std::to_string(col) + ": " + msg),
      source(src),
      line(ln),
      column(col),
      message(msg) {}

long Surface::total_degree() const { return std::max({x.total_degree(), y.total_degree(), z.total_degree()}); }

namespace {

constexpr std::size_t max_number_length = 1000;  // characters of one numeric literal
constexpr int max_nesting = 200;                 // parentheses and unary signs, against stack exhaustion
constexpr long max_coefficient_bits = 10000;     // about 3000 digits, numerator and denominator
// Domain ends enter every Taylor shift and pixel boundary of the exact layer raised to the
// degree of P: 64 bits each keeps those sizes moderate and is more than any domain needs.
constexpr unsigned long max_domain_bits = 64;

// A number's decimal text, shortened for a message.
std::string excerpt(const std::string& s) { return s.size() <= 40 ? s : s.substr(0, 20) + "..." + s.substr(s.size() - 8); }

// Bits of the largest numerator or denominator among the coefficients of p.
long coefficient_bits(const QPoly& p) {
  if (p.is_zero()) return 0;
  const fmpq_mpoly_struct* q = p.get();
  const long z = std::labs(_fmpz_vec_max_bits(q->zpoly->coeffs, q->zpoly->length));
  return z + static_cast<long>(std::max(fmpz_bits(fmpq_numref(q->content)), fmpz_bits(fmpq_denref(q->content))));
}

enum class Tok { number, ident, op, end };

struct Token {
  Tok kind = Tok::end;
  std::string text;  // identifier / operator ("**" is "^") / literal
  int column = 0;    // 1-based
  Rational value;    // numbers
};

class Lexer {
 public:
  Lexer(std::string_view line, int line_number, const std::string& source)
      : s_(line), line_(line_number), source_(source) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    std::size_t i = 0;
    while (true) {
      while (i < s_.size() && (s_[i] == ' ' || s_[i] == '\t' || s_[i] == '\r')) ++i;
      Token t;
      t.column = static_cast<int>(i) + 1;
      if (i >= s_.size() || s_[i] == '#') {
        t.kind = Tok::end;
        out.push_back(std::move(t));
        return out;
      }
      const char c = s_[i];
      if (std::isdigit(static_cast<unsigned char>(c)) ||
          (c == '.' && i + 1 < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i + 1])))) {
        std::size_t j = i;
        while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
        if (j < s_.size() && s_[j] == '.') {
          ++j;
          while (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) ++j;
        }
        if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
          std::size_t k = j + 1;
          if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
          if (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) {
            while (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) ++k;
            j = k;
          }
        }
        if (j < s_.size() && s_[j] == '.') {
          std::size_t k = j;
          while (k < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[k])) || s_[k] == '.')) ++k;
          fail(t.column, "malformed number '" + std::string(s_.substr(i, k - i)) + "'");
        }
        if (j < s_.size() && (std::isalpha(static_cast<unsigned char>(s_[j])) || s_[j] == '_'))
          fail(static_cast<int>(j) + 1,
               "missing '*' between '" + std::string(s_.substr(i, j - i)) + "' and '" + std::string(1, s_[j]) + "'");
        t.kind = Tok::number;
        t.text = std::string(s_.substr(i, j - i));
        if (t.text.size() > max_number_length)
          fail(t.column, "number with more than " + std::to_string(max_number_length) + " characters");
        const std::size_t e = t.text.find_first_of("eE");
        if (e != std::string::npos && t.text.find_first_not_of("+-0", e + 1) != std::string::npos &&
            t.text.size() - t.text.find_first_not_of("+-0", e + 1) > 3 &&
            std::atol(t.text.c_str() + t.text.find_first_not_of("+-0", e + 1)) > 1000)
          fail(t.column, "exponent of '" + t.text + "' out of range (at most 1000)");
        std::optional<Rational> r = Rational::parse(t.text);
        if (!r) fail(t.column, "malformed number '" + t.text + "'");
        t.value = std::move(*r);
        i = j;
      } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
        std::size_t j = i;
        while (j < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[j])) || s_[j] == '_')) ++j;
        t.kind = Tok::ident;
        t.text = std::string(s_.substr(i, j - i));
        i = j;
      } else if (c == '*' && i + 1 < s_.size() && s_[i + 1] == '*') {
        t.kind = Tok::op;
        t.text = "^";
        i += 2;
      } else if (std::strchr("+-*/^(),[]", c) != nullptr) {
        t.kind = Tok::op;
        t.text = std::string(1, c);
        ++i;
      } else {
        const unsigned char uc = static_cast<unsigned char>(c);
        fail(t.column, uc >= 0x80 || !std::isprint(uc) ? "unexpected non-ASCII or control character"
                                                        : std::string("unexpected character '") + c + "'");
      }
      out.push_back(std::move(t));
    }
  }

 private:
  [[noreturn]] void fail(int column, const std::string& message) const {
    throw ParseError(source_, line_, column, message);
  }
  std::string_view s_;
  int line_;
  const std::string& source_;
};

// Polynomial expressions over one line's tokens.
class ExprParser {
 public:
  ExprParser(const std::vector<Token>& toks, std::size_t pos, int line, const std::string& source, int max_degree)
      : t_(toks), i_(pos), line_(line), source_(source), max_degree_(max_degree) {}

  QPoly parse_all(const std::string& what) {
    if (peek().kind == Tok::end) fail(peek().column, "expected a polynomial in u, v after '" + what + "'");
    QPoly p = expr();
    if (peek().kind != Tok::end) {
      const Token& t = peek();
      if (t.kind == Tok::op && t.text == ")") fail(t.column, "unbalanced ')'");
      fail(t.column, "expected an operator before '" + t.text + "'");
    }
    return p;
  }

 private:
  const Token& peek() const { return t_[i_]; }
  bool is_op(const char* op) const { return peek().kind == Tok::op && peek().text == op; }
  [[noreturn]] void fail(int column, const std::string& message) const {
    throw ParseError(source_, line_, column, message);
  }
  void check_degree(const QPoly& p, int column) const {
    if (p.total_degree() > max_degree_)
      fail(column, "degree " + std::to_string(p.total_degree()) + " exceeds the maximum total degree " +
                       std::to_string(max_degree_) + " of a surface component");
    check_bits(p, column);
  }
  // Every operator's result is checked, so no intermediate value exceeds the limit
  // by more than one operation: the parse stays linear in the length of the text.
  void check_bits(const QPoly& p, int column) const {
    if (coefficient_bits(p) > max_coefficient_bits)
      fail(column, "coefficients too large (more than " + std::to_string(max_coefficient_bits) + " bits)");
  }
  struct Nest {
    ExprParser& p;
    Nest(ExprParser& parser, int column) : p(parser) {
      if (++p.depth_ > max_nesting)
        p.fail(column, "nested too deeply (more than " + std::to_string(max_nesting) + " parentheses or signs)");
    }
    ~Nest() { --p.depth_; }
  };

  QPoly expr() {
    QPoly p = term();
    while (is_op("+") || is_op("-")) {
      const bool plus = peek().text == "+";
      const int column = peek().column;
      ++i_;
      QPoly q = term();
      p = plus ? p + q : p - q;
      // Sums of fractions grow their denominators (1/3 + 1/7 + 1/11 ...).
      check_bits(p, column);
    }
    return p;
  }

  QPoly term() {
    QPoly p = unary();
    while (is_op("*") || is_op("/")) {
      const Token& op = peek();
      const bool times = op.text == "*";
      const int column = op.column;
      ++i_;
      const int operand_column = peek().column;
      QPoly q = unary();
      if (times) {
        if (p.total_degree() + q.total_degree() > max_degree_)
          fail(column, "degree " + std::to_string(p.total_degree() + q.total_degree()) +
                           " exceeds the maximum total degree " + std::to_string(max_degree_) +
                           " of a surface component");
        p = p * q;
        check_degree(p, column);
      } else {
        if (!q.is_constant())
          fail(operand_column, "division by a polynomial in u, v (only constant divisors are allowed)");
        const Rational c = q.constant();
        if (c.is_zero()) fail(operand_column, "division by zero");
        p = (Rational(1) / c) * p;
        check_bits(p, column);
      }
    }
    return p;
  }

  QPoly unary() {
    const Nest nest(*this, peek().column);
    if (is_op("-")) {
      ++i_;
      return -unary();
    }
    if (is_op("+")) {
      ++i_;
      return unary();
    }
    return power();
  }

  QPoly power() {
    QPoly base = primary();
    if (!is_op("^")) return base;
    const int column = peek().column;
    ++i_;
    const Token& e = peek();
    if (e.kind != Tok::number || !fmpz_is_one(e.value.den()) || e.value.sign() < 0 ||
        e.text.find_first_not_of("0123456789") != std::string::npos)
      fail(e.column, "the exponent must be a non-negative integer");
    if (fmpz_cmp_si(e.value.num(), 1000) > 0) fail(e.column, "exponent " + e.text + " is too large");
    const long n = fmpz_get_si(e.value.num());
    ++i_;
    if (is_op("^")) fail(peek().column, "ambiguous power a^b^c: use parentheses");
    if (base.is_constant() && n > 1 && coefficient_bits(base) * n > max_coefficient_bits)
      fail(column, "coefficients too large (more than " + std::to_string(max_coefficient_bits) + " bits)");
    if (base.total_degree() * n > max_degree_)
      fail(column, "degree " + std::to_string(base.total_degree() * n) + " exceeds the maximum total degree " +
                       std::to_string(max_degree_) + " of a surface component");
    QPoly r = base.pow(static_cast<unsigned long>(n));
    check_degree(r, column);
    return r;
  }

  QPoly primary() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::number: {
        ++i_;
        QPoly c(t.value);
        if (peek().kind == Tok::ident)
          fail(peek().column, "missing '*' between '" + t.text + "' and '" + peek().text + "'");
        if (is_op("(")) fail(peek().column, "missing '*' before '('");
        return c;
      }
      case Tok::ident: {
        ++i_;
        QPoly r;
        if (t.text == "u") {
          r = QPoly::u();
        } else if (t.text == "v") {
          r = QPoly::v();
        } else {
          fail(t.column, "unknown variable '" + t.text + "' (polynomials are in u and v)");
        }
        if (peek().kind == Tok::ident || peek().kind == Tok::number || is_op("("))
          fail(peek().column, "missing '*' after '" + t.text + "'");
        return r;
      }
      case Tok::op:
        if (t.text == "(") {
          const int open = t.column;
          ++i_;
          if (is_op(")")) fail(peek().column, "empty parentheses");
          QPoly p = expr();
          if (!is_op(")")) {
            if (peek().kind == Tok::end) fail(open, "unclosed '('");
            fail(peek().column, "expected ')' or an operator before '" + peek().text + "'");
          }
          ++i_;
          if (peek().kind == Tok::ident || peek().kind == Tok::number || is_op("("))
            fail(peek().column, "missing '*' after ')'");
          return p;
        }
        fail(t.column, "unexpected '" + t.text + "'");
      case Tok::end:
        break;
    }
    fail(t.column, "unexpected end of line: expected a number, u, v or '('");
  }

  const std::vector<Token>& t_;
  std::size_t i_;
  int line_;
  const std::string& source_;
  int max_degree_;
  int depth_ = 0;
};

struct Statement {
  int line = 0, column = 0;
  bool present() const { return line > 0; }
};

std::string where(const Statement& s) { return "line " + std::to_string(s.line); }

// Binomial coefficients and Bernstein polynomials B_i^n(t) = C(n,i) t^i (1-t)^(n-i).
QPoly bernstein(int i, int n, const QPoly& t) {
  fmpz_t c;
  fmpz_init(c);
  fmpz_bin_uiui(c, static_cast<unsigned long>(n), static_cast<unsigned long>(i));
  const Rational coefficient = Rational::from_fmpz(c);
  fmpz_clear(c);
  const QPoly one_minus = QPoly(Rational(1)) - t;
  return coefficient * (t.pow(static_cast<unsigned long>(i)) * one_minus.pow(static_cast<unsigned long>(n - i)));
}

class SurfaceParser {
 public:
  SurfaceParser(const std::string& source, const ParseOptions& options) : source_(source), options_(options) {}

  Surface run(std::string_view text) {
    int line_number = 0;
    std::size_t start = 0;
    // Lines end at '\n'; a final '\n' does not start another line.
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      ++line_number;
      line(text.substr(start, end - start), line_number);
      start = end + 1;
    }
    last_line_ = line_number;
    return finish();
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw ParseError(source_, line, column, message);
  }
  [[noreturn]] void fail_end(const std::string& message) const {
    fail(last_line_ + 1, 1, "end of file: " + message);
  }

  void line(std::string_view text, int n) {
    const std::vector<Token> toks = Lexer(text, n, source_).run();
    if (toks.front().kind == Tok::end) return;
    if (points_missing() > 0) {
      control_point_line(toks, n);
      return;
    }
    const Token& head = toks.front();
    if (head.kind != Tok::ident)
      fail(n, head.column, "expected a statement (domain, height, x, y, z or bezier), found '" + head.text + "'");
    const std::string& k = head.text;
    if (k == "domain") {
      take(domain_, n, head.column, "domain");
      domain(toks, n);
    } else if (k == "height") {
      conflicts(n, head.column, "height", {{&x_, "x"}, {&y_, "y"}, {&z_, "z"}, {&bezier_, "bezier"}});
      take(height_, n, head.column, "height");
      surface_.z = ExprParser(toks, 1, n, source_, options_.max_degree).parse_all("height");
    } else if (k == "x" || k == "y" || k == "z") {
      Statement& s = k == "x" ? x_ : k == "y" ? y_ : z_;
      conflicts(n, head.column, k, {{&height_, "height"}, {&bezier_, "bezier"}});
      take(s, n, head.column, k);
      (k == "x" ? surface_.x : k == "y" ? surface_.y : surface_.z) =
          ExprParser(toks, 1, n, source_, options_.max_degree).parse_all(k);
    } else if (k == "bezier") {
      conflicts(n, head.column, "bezier", {{&height_, "height"}, {&x_, "x"}, {&y_, "y"}, {&z_, "z"}});
      take(bezier_, n, head.column, "bezier");
      bezier_header(toks, n);
    } else {
      fail(n, head.column, "unknown statement '" + k + "' (expected domain, height, x, y, z or bezier)");
    }
  }

  void take(Statement& s, int n, int column, const std::string& name) {
    if (s.present()) fail(n, column, "duplicate '" + name + "' (first at " + where(s) + ")");
    s.line = n;
    s.column = column;
  }

  void conflicts(int n, int column, const std::string& name,
                 std::initializer_list<std::pair<const Statement*, const char*>> others) const {
    for (const auto& [s, other] : others)
      if (s->present())
        fail(n, column, "'" + name + "' cannot be combined with '" + other + "' (" + where(*s) +
                            "): give either height, or x, y and z, or bezier");
  }

  // A constant: [sign] number [/ number], from toks[i]; advances i.
  Rational constant(const std::vector<Token>& toks, std::size_t& i, int n, const std::string& what) {
    bool negative = false;
    while (toks[i].kind == Tok::op && (toks[i].text == "-" || toks[i].text == "+")) {
      if (toks[i].text == "-") negative = !negative;
      ++i;
    }
    if (toks[i].kind != Tok::number)
      fail(n, toks[i].column,
           toks[i].kind == Tok::end ? "expected " + what : "expected " + what + ", found '" + toks[i].text + "'");
    Rational r = toks[i++].value;
    if (toks[i].kind == Tok::op && toks[i].text == "/") {
      ++i;
      if (toks[i].kind != Tok::number) fail(n, toks[i].column, "expected a denominator after '/'");
      if (toks[i].value.is_zero()) fail(n, toks[i].column, "division by zero");
      r = r / toks[i++].value;
    }
    return negative ? -r : r;
  }

  void domain(const std::vector<Token>& toks, int n) {
    std::size_t i = 1;
    const char* names[4] = {"u0", "u1", "v0", "v1"};
    Rational* out[4] = {&surface_.domain.u0, &surface_.domain.u1, &surface_.domain.v0, &surface_.domain.v1};
    int columns[4];
    for (int k = 0; k < 4; ++k) {
      columns[k] = toks[i].column;
      if (toks[i].kind == Tok::end)
        fail(n, toks[i].column, std::string("expected ") + names[k] + ": 'domain u0 u1 v0 v1' takes four numbers");
      *out[k] = constant(toks, i, n, std::string("a number for ") + names[k]);
    }
    if (toks[i].kind != Tok::end)
      fail(n, toks[i].column, "'domain u0 u1 v0 v1' takes four numbers; unexpected '" + toks[i].text + "'");
    for (int k = 0; k < 4; ++k)
      if (fmpz_bits(out[k]->num()) > max_domain_bits || fmpz_bits(out[k]->den()) > max_domain_bits)
        fail(n, columns[k], std::string("domain end ") + names[k] + " = " + excerpt(out[k]->str()) +
                                " too large: numerator and denominator must have at most " +
                                std::to_string(max_domain_bits) + " bits (about 19 digits)");
    const Domain& d = surface_.domain;
    if (!(d.u0 < d.u1))
      fail(n, columns[1], "empty domain: u1 = " + d.u1.str() + " must be greater than u0 = " + d.u0.str());
    if (!(d.v0 < d.v1))
      fail(n, columns[3], "empty domain: v1 = " + d.v1.str() + " must be greater than v0 = " + d.v0.str());
  }

  void bezier_header(const std::vector<Token>& toks, int n) {
    const int limit = options_.max_degree;
    std::size_t i = 1;
    int degrees[2];
    for (int k = 0; k < 2; ++k) {
      const Token& t = toks[i];
      if (t.kind != Tok::number || !fmpz_is_one(t.value.den()) ||
          t.text.find_first_not_of("0123456789") != std::string::npos)
        fail(n, t.column, std::string("'bezier M N' takes two positive integer degrees; expected ") +
                              (k == 0 ? "M" : "N") + (t.kind == Tok::end ? "" : ", found '" + t.text + "'"));
      if (fmpz_sgn(t.value.num()) <= 0 || fmpz_cmp_si(t.value.num(), limit) > 0)
        fail(n, t.column, std::string("bezier degree ") + (k == 0 ? "M" : "N") + " = " + t.text +
                              " must be between 1 and " + std::to_string(limit));
      degrees[k] = static_cast<int>(fmpz_get_si(t.value.num()));
      ++i;
    }
    if (toks[i].kind != Tok::end) fail(n, toks[i].column, "unexpected '" + toks[i].text + "' after 'bezier M N'");
    if (degrees[0] + degrees[1] > limit)
      fail(n, toks[1].column, "bezier total degree M + N = " + std::to_string(degrees[0] + degrees[1]) +
                                  " exceeds the maximum " + std::to_string(limit));
    surface_.bezier_m = degrees[0];
    surface_.bezier_n = degrees[1];
    points_expected_ = static_cast<std::size_t>((degrees[0] + 1) * (degrees[1] + 1));
  }

  std::size_t points_missing() const { return points_expected_ - surface_.control_points.size(); }

  void control_point_line(const std::vector<Token>& toks, int n) {
    if (toks.front().kind == Tok::ident)
      fail(n, toks.front().column,
           "expected a control point 'X Y Z', found '" + toks.front().text + "': " + std::to_string(points_missing()) +
               " of the " + std::to_string(points_expected_) + " control points of 'bezier' (" + where(bezier_) +
               ") are missing");
    std::size_t i = 0;
    std::vector<Rational> values;
    std::vector<int> columns;
    auto separator = [&](const Token& t) {
      return t.kind == Tok::op && (t.text == "," || t.text == "[" || t.text == "]" || t.text == "(" || t.text == ")");
    };
    while (toks[i].kind != Tok::end) {
      if (separator(toks[i])) {
        ++i;
        continue;
      }
      columns.push_back(toks[i].column);
      values.push_back(constant(toks, i, n, "a coordinate"));
    }
    if (values.size() % 3 != 0)
      fail(
          n, columns[values.size() / 3 * 3],
          "a control point needs three coordinates X Y Z; this line has " + std::to_string(values.size()) + " numbers");
    const std::size_t points = values.size() / 3;
    if (points > points_missing())
      fail(n, columns[3 * points_missing()],
           "too many control points: 'bezier " + std::to_string(surface_.bezier_m) + " " +
               std::to_string(surface_.bezier_n) + "' has " + std::to_string(points_expected_));
    for (std::size_t p = 0; p < points; ++p)
      surface_.control_points.push_back({values[3 * p], values[3 * p + 1], values[3 * p + 2]});
  }

  // The components as built (a Bézier's from its control points and domain) within the coefficient limit.
  Surface checked(Surface s) const {
    for (const auto& [p, name] : {std::pair{&s.x, "x"}, std::pair{&s.y, "y"}, std::pair{&s.z, "z"}})
      if (coefficient_bits(*p) > max_coefficient_bits)
        fail_end(std::string("the surface's ") + name + " has coefficients too large (more than " +
                 std::to_string(max_coefficient_bits) + " bits)");
    return s;
  }

  Surface finish() { return checked(build()); }

  Surface build() {
    if (points_missing() > 0)
      fail_end(std::to_string(points_missing()) + " of the " + std::to_string(points_expected_) +
               " control points of 'bezier' (" + where(bezier_) + ") are missing");
    if (bezier_.present()) {
      const Domain d = surface_.domain;
      Surface s = bezier_surface(surface_.bezier_m, surface_.bezier_n, surface_.control_points, d);
      return s;
    }
    if (!height_.present() && !x_.present() && !y_.present() && !z_.present())
      fail_end("no surface: expected 'height', or 'x', 'y' and 'z', or 'bezier'");
    if (!domain_.present()) fail_end("missing 'domain u0 u1 v0 v1'");
    if (height_.present()) {
      surface_.kind = SurfaceKind::height;
      surface_.x = QPoly::u();
      surface_.y = QPoly::v();
      return surface_;
    }
    for (const auto& [s, name] : {std::pair{&x_, "x"}, std::pair{&y_, "y"}, std::pair{&z_, "z"}})
      if (!s->present()) fail_end(std::string("missing '") + name + "': a parameterization needs x, y and z");
    surface_.kind = SurfaceKind::parametric;
    return surface_;
  }

  const std::string& source_;
  ParseOptions options_;
  Surface surface_;
  Statement domain_, height_, x_, y_, z_, bezier_;
  std::size_t points_expected_ = 0;
  int last_line_ = 0;
};

}  // namespace

Surface parse_surface(std::string_view text, const std::string& source, const ParseOptions& options) {
  return SurfaceParser(source, options).run(text);
}

Surface read_surface_file(const std::string& path, const ParseOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read: " + std::strerror(errno));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return parse_surface(buffer.str(), path, options);
}

Surface height_surface(const QPoly& h, const Domain& domain) {
  Surface s;
  s.kind = SurfaceKind::height;
  s.domain = domain;
  s.x = QPoly::u();
  s.y = QPoly::v();
  s.z = h;
  return s;
}

Surface parametric_surface(const QPoly& x, const QPoly& y, const QPoly& z, const Domain& domain) {
  Surface s;
  s.kind = SurfaceKind::parametric;
  s.domain = domain;
  s.x = x;
  s.y = y;
  s.z = z;
  return s;
}

Surface bezier_surface(int m, int n, const std::vector<std::array<Rational, 3>>& points, const Domain& domain) {
  if (m < 1 || n < 1 || points.size() != static_cast<std::size_t>((m + 1) * (n + 1)))
    throw std::invalid_argument("bezier_surface: need degrees >= 1 and (m+1)(n+1) control points");
  Surface s;
  s.kind = SurfaceKind::bezier;
  s.domain = domain;
  s.bezier_m = m;
  s.bezier_n = n;
  s.control_points = points;
  const QPoly u = QPoly::u(), v = QPoly::v();
  std::vector<QPoly> bu, bv;
  for (int k = 0; k <= m; ++k) bu.push_back(bernstein(k, m, u));
  for (int l = 0; l <= n; ++l) bv.push_back(bernstein(l, n, v));
  for (int l = 0; l <= n; ++l)
    for (int k = 0; k <= m; ++k) {
      const QPoly basis = bu[k] * bv[l];
      const std::array<Rational, 3>& p = points[static_cast<std::size_t>(l * (m + 1) + k)];
      s.x = s.x + p[0] * basis;
      s.y = s.y + p[1] * basis;
      s.z = s.z + p[2] * basis;
    }
  return s;
}


namespace {

std::string point_text(const Rational& u, const Rational& v) {
  return "(u, v) = (" + u.str() + ", " + v.str() + ")";
}

}  // namespace

std::vector<std::string> parametrization_warnings(const Surface& s) {
  const QPoly xu = s.x.derivative(var_u), yu = s.y.derivative(var_u), zu = s.z.derivative(var_u);
  const QPoly xv = s.x.derivative(var_v), yv = s.y.derivative(var_v), zv = s.z.derivative(var_v);
  // The normal Phi_u x Phi_v.
  const QPoly n[3] = {yu * zv - zu * yv, zu * xv - xu * zv, xu * yv - yu * xv};
  // Singular everywhere: the computations refuse it themselves (det I = 0), no warning needed.
  if (n[0].is_zero() && n[1].is_zero() && n[2].is_zero()) return {};
  // A common factor g of the components: the parametrization is singular along g = 0.
  QPoly g;
  for (const QPoly& c : n) {
    if (c.is_zero()) continue;
    if (g.is_zero()) {
      g = c;
    } else {
      QPoly r;
      if (!fmpq_mpoly_gcd(r.get(), g.get(), c.get(), qctx())) return {};
      g = r;
    }
  }
  const Domain& d = s.domain;
  constexpr int steps = 16;
  std::optional<std::pair<Rational, Rational>> positive, negative;
  const QPoly w = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];  // |Phi_u x Phi_v|^2
  const Rational du = (d.u1 - d.u0) / Rational(steps), dv = (d.v1 - d.v0) / Rational(steps);
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j) {
      const Rational u = d.u0 + du * Rational(i), v = d.v0 + dv * Rational(j);
      if (w.evaluate(u, v).is_zero())
        return {warning("singular-parametrization",
                        "the parametrization is singular at " + point_text(u, v) + " (Phi_u x Phi_v = 0: no tangent plane)")};
      if (!g.is_constant()) {
        const int sign = g.evaluate(u, v).sign();
        if (sign > 0 && !positive) positive.emplace(u, v);
        if (sign < 0 && !negative) negative.emplace(u, v);
      }
    }
  if (positive && negative)
    return {warning("singular-parametrization", "the parametrization is singular along the curve " + g.str() +
                                                    " = 0, which crosses the domain between " +
                                                    point_text(positive->first, positive->second) + " and " +
                                                    point_text(negative->first, negative->second))};
  return {};
}

}  // namespace jetridge::polysurf
