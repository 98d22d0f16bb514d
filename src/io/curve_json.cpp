// Implementation of certmesh/io/curve_json.hpp.
#include "certmesh/io/curve_json.hpp"

#include <limits>
#include <map>

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/error.hpp"
#include "certmesh/io/json.hpp"
#include "certmesh/io/read_file.hpp"

namespace certmesh::io {
namespace {

// The curve named in messages: its index and, when given, its curve_id.
std::string curve_label(std::size_t index, const JsonValue& entry) {
  std::string label = "curve " + std::to_string(index);
  if (const JsonValue* id = entry.find("curve_id"); id != nullptr && id->is_number())
    label += " (curve_id " + shorten_for_message(id->text) + ")";
  return label;
}

// What every reader of one curve needs: where it is and the number limit.
struct CurveContext {
  const std::string& source;
  std::size_t index;
  std::size_t max_bits;
  InputError error(const JsonValue& at, const std::string& message) const {
    return json_error(source, at, message, {index});
  }
};

Point2 read_point(const JsonValue& v, const CurveContext& cx, const std::string& what) {
  if (!v.is_array() || v.items.size() != 2)
    throw cx.error(v, what + ": expected a point [x, y], found " +
                          (v.is_array() ? "an array of " + std::to_string(v.items.size()) + " values"
                                        : std::string(kind_name(v.kind))));
  return Point2{json_rational(v.items[0], cx.source, what + " x", cx.max_bits),
                json_rational(v.items[1], cx.source, what + " y", cx.max_bits)};
}

// "weights" (or TriWild's spelling "weigths", src/triwild/feature.cpp of the TriWild
// repository): one positive number per pole.
std::vector<Rational> read_weights(const JsonValue& entry, std::size_t poles, const CurveContext& cx,
                                   const std::string& label) {
  const JsonValue* list = entry.find("weights");
  const JsonValue* misspelt = entry.find("weigths");
  if (list != nullptr && misspelt != nullptr)
    throw cx.error(*misspelt, label + ": both \"weights\" and \"weigths\" given (one list of weights, please)");
  if (list == nullptr) list = misspelt;
  if (list == nullptr) throw cx.error(entry, label + ": a RationalBezier needs \"weights\" (one per pole)");
  if (!list->is_array()) throw cx.error(*list, label + ": \"weights\" must be an array of numbers");
  if (list->items.size() != poles)
    throw cx.error(*list, label + ": " + std::to_string(list->items.size()) + " weights for " + std::to_string(poles) +
                              " poles (one weight per pole)");
  std::vector<Rational> weights;
  for (std::size_t k = 0; k < list->items.size(); ++k) {
    const std::string what = label + " weight " + std::to_string(k);
    weights.push_back(json_rational(list->items[k], cx.source, what, cx.max_bits));
    if (sign_of(weights.back()) <= 0)
      throw cx.error(list->items[k], what + " is " + to_decimal(weights.back(), 8) + " (weights must be positive)");
  }
  return weights;
}

InputCurve read_curve(const JsonValue& entry, const CurveContext& cx) {
  const std::string& source = cx.source;
  const std::size_t index = cx.index;
  if (!entry.is_object())
    throw cx.error(entry, "curve " + std::to_string(index) + ": expected an object, found " + kind_name(entry.kind));
  const std::string label = curve_label(index, entry);
  InputCurve curve;
  curve.source_line = entry.line;
  curve.id = static_cast<long long>(index);
  if (const JsonValue* id = entry.find("curve_id"); id != nullptr)
    curve.id = json_integer(*id, source, label + " curve_id",
                            std::numeric_limits<long long>::min(),
                            std::numeric_limits<long long>::max());

  const JsonValue& type = json_required(entry, "type", source, label);
  if (!type.is_string()) throw cx.error(type, label + ": \"type\" must be a string");
  std::vector<Point2> poles;
  std::vector<Rational> weights;
  const bool rational = type.text == "RationalBezier";
  if (type.text == "BezierCurve" || rational) {
    const JsonValue& list = json_required(entry, "poles", source, label);
    if (!list.is_array()) throw cx.error(list, label + ": \"poles\" must be an array of points");
    for (std::size_t k = 0; k < list.items.size(); ++k)
      poles.push_back(read_point(list.items[k], cx, label + " pole " + std::to_string(k)));
    if (poles.size() < 2)
      throw cx.error(list, label + ": needs at least 2 poles, has " + std::to_string(poles.size()));
    if (const JsonValue* degree = entry.find("degree"); degree != nullptr) {
      const long long stated = json_integer(*degree, source, label + " degree", 0,
                                            std::numeric_limits<long long>::max());
      if (stated != static_cast<long long>(poles.size()) - 1)
        throw cx.error(*degree, label + ": stated degree " + std::to_string(stated) + " disagrees with its " +
                                    std::to_string(poles.size()) + " poles (degree " +
                                    std::to_string(poles.size() - 1) + ")");
    }
    if (rational) weights = read_weights(entry, poles.size(), cx, label);
  } else if (type.text == "Line") {
    poles.push_back(read_point(json_required(entry, "start", source, label), cx, label + " start"));
    poles.push_back(read_point(json_required(entry, "end", source, label), cx, label + " end"));
  } else {
    throw cx.error(type, label + ": unknown type " + json_quote(type.text) +
                             " (expected \"BezierCurve\", \"RationalBezier\" or \"Line\")");
  }
  bool all_equal = true;
  for (const Point2& p : poles) all_equal = all_equal && p == poles.front();
  if (all_equal) throw cx.error(entry, label + ": zero-length curve (all control points are equal)");
  curve.curve = BezierCurve(std::move(poles));
  if (rational) {
    // Not regular (c' = 0 somewhere) is refused here: the pipeline's own regularity check
    // sees polynomial curves only.
    const RationalBezierCurve rc(curve.curve.poles, weights);
    try {
      require_regular(rc, label);
    } catch (const InputError& e) {
      throw cx.error(entry, e.what());
    }
    bool all_same = true;
    for (const Rational& w : weights) all_same = all_same && w == weights.front();
    if (!all_same) curve.weights = std::move(weights);  // equal weights: exactly the polynomial curve
  }
  return curve;
}

}  // namespace

CurveInput parse_curve_json(std::string_view text, const std::string& source_name, std::size_t max_bits) {
  const JsonValue doc = parse_json(text, source_name);
  if (!doc.is_array())
    throw json_error(source_name, doc, std::string("expected an array of curves at the top level, found ") +
                                           kind_name(doc.kind));
  CurveInput input;
  input.source_name = source_name;
  std::map<long long, std::size_t> explicit_ids;  // curve_id names a curve: no two the same
  for (std::size_t i = 0; i < doc.items.size(); ++i) {
    input.curves.push_back(read_curve(doc.items[i], CurveContext{source_name, i, max_bits}));
    if (doc.items[i].find("curve_id") == nullptr) continue;
    const auto [it, fresh] = explicit_ids.emplace(input.curves.back().id, i);
    if (!fresh)
      throw json_error(source_name, doc.items[i],
                       "curve " + std::to_string(i) + " has the same curve_id " + std::to_string(it->first) +
                           " as curve " + std::to_string(it->second) + " (curve_id names a curve in messages and output)",
                       {it->second, i});
  }
  if (input.curves.empty()) throw json_error(source_name, doc, "the curve list is empty");
  return input;
}

void write_curve_json(std::ostream& out, const CurveInput& input) {
  auto number = [](const Rational& r) {
    const std::string f = to_fraction_string(r);
    return f.find('/') == std::string::npos ? f : "\"" + f + "\"";
  };
  out << "[\n";
  for (std::size_t i = 0; i < input.curves.size(); ++i) {
    const InputCurve& c = input.curves[i];
    out << " {\"type\": \"" << (c.is_rational() ? "RationalBezier" : "BezierCurve") << "\", \"curve_id\": " << c.id
        << ", \"degree\": " << c.curve.degree() << ", \"poles\": [";
    for (std::size_t k = 0; k < c.curve.poles.size(); ++k)
      out << (k ? ", " : "") << "[" << number(c.curve.poles[k].x) << ", " << number(c.curve.poles[k].y) << "]";
    out << "]";
    if (c.is_rational()) {
      out << ", \"weights\": [";
      for (std::size_t k = 0; k < c.weights.size(); ++k) out << (k ? ", " : "") << number(c.weights[k]);
      out << "]";
    }
    out << "}" << (i + 1 < input.curves.size() ? "," : "") << "\n";
  }
  out << "]\n";
}

CurveInput read_curve_json(const std::string& path, std::size_t max_bits) {
  return parse_curve_json(read_file_bytes(path), path, max_bits);
}

}  // namespace certmesh::io
