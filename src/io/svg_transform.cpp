// Implementation of src/io/svg_transform.hpp.
#include "svg_transform.hpp"

#include "svg_xml.hpp"

#include "certmesh/exact/decimal.hpp"

#include <cctype>
#include <vector>

namespace certmesh::io::svg_detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Rotation by a multiple of 90 degrees (cosine and sine in {0, 1, -1}).
Affine exact_rotation(const Rational& degrees, const std::string& what, const ErrorSite& site) {
  const Rational quarters = degrees / 90;
  if (denominator_of(quarters) != 1)
    throw InputError(what + ": rotate(" + to_decimal(degrees, 12) +
                         ") is not a multiple of 90 degrees; its cosine is irrational, so the "
                         "transformed curves could not be exact",
                     site);
  const long k = static_cast<long>(((numerator_of(quarters) % 4) + 4) % 4);
  const int cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  return {cs[k][0], cs[k][1], -cs[k][1], cs[k][0], 0, 0};
}

Rational exact_tangent(const Rational& degrees, const std::string& what, const std::string& function,
                       const ErrorSite& site) {
  const Rational eighths = degrees / 45;
  if (denominator_of(eighths) == 1) {
    const long k = static_cast<long>(((numerator_of(eighths) % 4) + 4) % 4);
    if (k == 0) return Rational(0);
    if (k == 1) return Rational(1);
    if (k == 3) return Rational(-1);
  }
  throw InputError(what + ": " + function + "(" + to_decimal(degrees, 12) +
                       ") has no rational tangent (only multiples of 45 degrees other than 90 are exact)",
                   site);
}

struct Argument {
  Rational value;
  std::string unit;  // as written after the number ("", "px", "deg", "%"...)
};

class TransformParser {
 public:
  TransformParser(const std::string& text, TransformSyntax syntax, const std::string& what, const ErrorSite& site)
      : s_(text, what, site),
        text_(text), syntax_(syntax), what_(what), site_(site) {}

  Affine run() {
    Affine total;
    std::string trimmed = text_;
    while (!trimmed.empty() && is_space(trimmed.back())) trimmed.pop_back();
    while (!trimmed.empty() && is_space(trimmed.front())) trimmed.erase(trimmed.begin());
    if (trimmed == "none") return total;
    s_.skip_whitespace();
    if (s_.peek() == ',') s_.fail("a comma before the first transform");
    while (!s_.at_end()) {
      total = total.then_inner(function());
      bool comma = false;
      while (s_.peek() == ',' || is_space(s_.peek())) comma = s_.take() == ',' || comma;
      if (comma && s_.at_end()) s_.fail("a trailing comma after the last transform");
    }
    if (total.a * total.d - total.b * total.c == 0)
      throw InputError(what_ + ": transform \"" + text_ + "\" is singular (it flattens the drawing)", site_);
    return total;
  }

 private:
  // name ( wsp* number (comma-wsp? number)* wsp* )
  Affine function() {
    std::string name;
    while (std::isalnum(static_cast<unsigned char>(s_.peek())) != 0) name += s_.take();
    if (name.empty()) s_.fail("expected a transform name");
    if (syntax_ == TransformSyntax::Css) name = lower(name);
    s_.skip_whitespace();
    if (s_.take() != '(') s_.fail("expected '(' after " + name);
    std::vector<Argument> v;
    s_.skip_whitespace();
    while (s_.peek() != ')') {
      if (v.empty() && s_.peek() == ',') s_.fail("a comma before the first argument of " + name);
      if (!s_.number_here()) s_.fail(v.empty() ? "expected a number after '('" : "expected a number or ')'");
      Argument a{s_.number(), {}};
      while (std::isalpha(static_cast<unsigned char>(s_.peek())) != 0 || s_.peek() == '%') a.unit += s_.take();
      v.push_back(std::move(a));
      s_.skip_whitespace();
      if (s_.peek() == ',') {
        s_.take();
        s_.skip_whitespace();
        if (!s_.number_here()) s_.fail("a trailing comma in the arguments of " + name + " (a number must follow)");
      }
      if (s_.peek() == '\0') s_.fail("expected ')' to close " + name);
    }
    s_.take();  // ')'
    return make(name, v);
  }

  void need(const std::string& name, const std::vector<Argument>& v, std::size_t lo, std::size_t hi) {
    if (v.size() >= lo && v.size() <= hi && !(name == "rotate" && v.size() == 2)) return;
    std::string counts = std::to_string(lo);
    if (hi == lo + 1) counts += " or " + std::to_string(hi);
    if (hi == lo + 2) counts += " or " + std::to_string(hi);  // rotate: 1 or 3
    s_.fail(name + " takes " + counts + " numbers, got " + std::to_string(v.size()));
  }

  Rational length(const std::string& name, const Argument& a) {
    if (a.unit.empty() || lower(a.unit) == "px") return a.value;
    if (a.unit == "%") s_.fail(name + ": a percentage (relative to a reference box) is not supported");
    s_.fail(name + ": unit '" + a.unit + "' is not supported (plain numbers or px)");
  }

  Rational number(const std::string& name, const Argument& a, bool percent_ok) {
    if (a.unit.empty()) return a.value;
    if (percent_ok && a.unit == "%") return a.value / 100;
    s_.fail(name + ": unit '" + a.unit + "' where a plain number is expected");
  }

  Rational degrees(const std::string& name, const Argument& a) {
    const std::string u = lower(a.unit);
    if (u.empty() || u == "deg") return a.value;
    if (u == "grad") return a.value * Rational(9, 10);
    if (u == "turn") return a.value * 360;
    if (u == "rad" && a.value == 0) return Rational(0);
    if (u == "rad") s_.fail(name + ": an angle in rad is an irrational number of degrees");
    s_.fail(name + ": unit '" + a.unit + "' is not an angle unit (deg, grad, turn)");
  }

  Affine make(const std::string& name, const std::vector<Argument>& v) {
    const bool css = syntax_ == TransformSyntax::Css;
    Affine m;
    if (name == "matrix") {
      need(name, v, 6, 6);
      m = {number(name, v[0], false), number(name, v[1], false), number(name, v[2], false),
           number(name, v[3], false), length(name, v[4]), length(name, v[5])};
    } else if (name == "translate") {
      need(name, v, 1, 2);
      m = Affine::translation(length(name, v[0]), v.size() > 1 ? length(name, v[1]) : Rational(0));
    } else if (name == "scale") {
      need(name, v, 1, 2);
      m.a = number(name, v[0], css);
      m.d = v.size() > 1 ? number(name, v[1], css) : m.a;
    } else if (name == "rotate") {
      need(name, v, 1, 3);
      m = exact_rotation(degrees(name, v[0]), what_, site_);
      if (v.size() == 3) {  // translate(cx, cy) rotate(a) translate(-cx, -cy)
        const Rational cx = length(name, v[1]), cy = length(name, v[2]);
        m = Affine::translation(cx, cy).then_inner(m).then_inner(Affine::translation(-cx, -cy));
      }
    } else if (name == (css ? "skewx" : "skewX")) {
      need(name, v, 1, 1);
      m.c = exact_tangent(degrees(name, v[0]), what_, "skewX", site_);
    } else if (name == (css ? "skewy" : "skewY")) {
      need(name, v, 1, 1);
      m.b = exact_tangent(degrees(name, v[0]), what_, "skewY", site_);
    } else if (css && name == "skew") {
      need(name, v, 1, 2);
      m.c = exact_tangent(degrees(name, v[0]), what_, "skew", site_);
      if (v.size() > 1) m.b = exact_tangent(degrees(name, v[1]), what_, "skew", site_);
    } else if (css && (name == "translatex" || name == "translatey")) {
      need(name, v, 1, 1);
      (name == "translatex" ? m.e : m.f) = length(name, v[0]);
    } else if (css && (name == "scalex" || name == "scaley")) {
      need(name, v, 1, 1);
      (name == "scalex" ? m.a : m.d) = number(name, v[0], true);
    } else {
      s_.fail("unknown transform '" + name + "'" + (css ? " (2D CSS transforms only)" : ""));
    }
    return m;
  }

  NumberScanner s_;
  const std::string& text_;
  TransformSyntax syntax_;
  const std::string& what_;
  const ErrorSite& site_;
};

}  // namespace

Affine parse_transform(const std::string& text, TransformSyntax syntax, const std::string& what,
                       const ErrorSite& site) {
  return TransformParser(text, syntax, what, site).run();
}

ViewBox parse_view_box(const std::string& text, const std::string& what, const ErrorSite& site) {
  NumberScanner s(text, what, site);
  ViewBox b;
  b.x = s.number();
  b.y = s.number();
  b.width = s.number();
  b.height = s.number();
  if (!s.at_end()) s.fail("a viewBox has exactly four numbers");
  if (b.width < 0 || b.height < 0) s.fail("negative viewBox width or height");
  return b;
}

Affine view_box_transform(const ViewBox& box, const std::string& preserve_aspect_ratio, const Rational& x,
                          const Rational& y, const Rational& width, const Rational& height,
                          const std::string& what, const ErrorSite& site) {
  std::vector<std::string> words;
  std::string word;
  for (char c : preserve_aspect_ratio + " ") {
    if (!is_space(c)) {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  if (!words.empty() && words.front() == "defer") words.erase(words.begin());  // for <image> only
  const std::string align = words.empty() ? "xMidYMid" : words[0];
  const std::string fit = words.size() > 1 ? words[1] : "meet";
  static const char* const kAligns[] = {"xMinYMin", "xMidYMin", "xMaxYMin", "xMinYMid", "xMidYMid",
                                        "xMaxYMid", "xMinYMax", "xMidYMax", "xMaxYMax"};
  int k = -1;
  for (int i = 0; i < 9; ++i)
    if (align == kAligns[i]) k = i;
  if ((k < 0 && align != "none") || words.size() > 2 || (fit != "meet" && fit != "slice"))
    throw InputError(what + ": preserveAspectRatio \"" + preserve_aspect_ratio + "\" is not valid", site);
  Rational sx = width / box.width, sy = height / box.height;
  if (k >= 0) sx = sy = fit == "meet" ? std::min(sx, sy) : std::max(sx, sy);
  Affine m{sx, 0, 0, sy, x - box.x * sx, y - box.y * sy};
  if (k >= 0) {  // align: 0 min, 1 mid, 2 max along each axis
    m.e += Rational(k % 3, 2) * (width - box.width * sx);
    m.f += Rational(k / 3, 2) * (height - box.height * sy);
  }
  return m;
}

}  // namespace certmesh::io::svg_detail
