// Implementation of src/io/svg_notes.hpp.
#include "svg_notes.hpp"

namespace certmesh::io::svg_detail {
namespace {

std::string count_of(std::size_t n, const std::string& singular, const std::string& plural = {}) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural.empty() ? singular + "s" : plural);
}

// "a, b and c" of the non-empty parts; empty when none.
std::string join(const std::vector<std::string>& parts, const char* last = ", ") {
  std::string out;
  for (std::size_t k = 0; k < parts.size(); ++k) out += (k == 0 ? "" : k + 1 == parts.size() ? last : ", ") + parts[k];
  return out;
}

void add(std::vector<std::string>& parts, std::size_t n, const std::string& text) {
  if (n > 0) parts.push_back(std::to_string(n) + " " + text);
}

}  // namespace

std::vector<std::string> svg_notes(const SvgCounts& c, const StyleSheet& sheet, const StyleResolver& styles) {
  std::vector<std::string> notes;
  std::vector<std::string> used;
  const std::size_t filled = c.filled_nonzero + c.filled_evenodd;
  if (filled > 0) {
    const std::string rules = c.filled_evenodd == 0   ? "nonzero"
                              : c.filled_nonzero == 0 ? "evenodd"
                                                      : std::to_string(c.filled_nonzero) + " nonzero, " +
                                                            std::to_string(c.filled_evenodd) + " evenodd";
    used.push_back(count_of(filled, "filled element") + " (" + rules + ")");
  }
  if (c.stroke_only > 0) used.push_back(count_of(c.stroke_only, "stroke-only element") + " as feature curves");
  if (!used.empty())
    notes.push_back("used " + join(used, " and ") +
                    (c.instanced > 0 ? "; " + std::to_string(c.instanced) + " of them drawn through <use>" : ""));

  std::vector<std::string> skipped;
  bool first_container = true;
  for (const auto& [container, n] : c.skipped_in) {
    skipped.push_back(first_container ? count_of(n, "shape") + " in " + container + " (drawn only through <use>)"
                                      : std::to_string(n) + " in " + container);
    first_container = false;
  }
  add(skipped, c.hidden, "hidden (visibility)");
  add(skipped, c.display_none, "display:none");
  add(skipped, c.opacity_zero, "with opacity 0");
  add(skipped, c.unpainted, "with neither fill nor stroke");
  add(skipped, c.empty, "empty (no segments)");
  add(skipped, c.use_missing, "<use> with a missing target");
  add(skipped, c.use_external, "<use> of another file");
  add(skipped, c.use_undrawable, "<use> of an element that is never drawn");
  if (!skipped.empty()) notes.push_back("skipped " + join(skipped));

  std::vector<std::string> elements;
  for (const auto& [name, n] : c.ignored_elements) add(elements, n, name);
  add(elements, c.ignored_style_elements, "<style> not of type text/css");
  if (!elements.empty()) notes.push_back("ignored " + join(elements));

  std::vector<std::string> effects;
  for (const auto& [name, n] : styles.ignored_effects()) effects.push_back(name + " on " + count_of(n, "element"));
  if (!effects.empty())
    notes.push_back("ignored " + join(effects) + " (the shapes are used without these effects)");

  std::vector<std::string> css;
  if (sheet.skipped_selectors > 0)
    css.push_back(count_of(sheet.skipped_selectors, "selector") + " (e.g. `" + sheet.skipped_example +
                  "`; read are type, *, .class, #id and the combinators ' ' and '>')");
  for (const auto& [name, n] : sheet.skipped_at_rules) css.push_back(count_of(n, name + " rule"));
  if (styles.ignored_var() > 0) css.push_back(count_of(styles.ignored_var(), "declaration") + " using var()");
  std::map<std::string, std::size_t> ignored = styles.ignored_properties();
  for (const auto& [name, n] : sheet.declared)
    if (!decides_domain(name)) ignored[name] += n;
  if (sheet.malformed_declarations > 0) ignored["(malformed)"] += sheet.malformed_declarations;
  std::size_t others = 0;
  std::vector<std::string> names;
  for (const auto& [name, n] : ignored) {
    others += n;
    if (names.size() < 4) names.push_back(name);
  }
  if (others > 0)
    css.push_back(count_of(others, "declaration") + " of properties that do not decide the domain (" + join(names) +
                  (ignored.size() > names.size() ? ", ..." : "") + ")");
  if (!css.empty()) notes.push_back("ignored CSS: " + join(css));

  if (c.closed_subpaths > 0)
    notes.push_back("closed " + count_of(c.closed_subpaths, "open subpath") +
                    " of filled elements with a straight segment (SVG fills them as if closed)");
  if (c.approximated_arcs > 0)
    notes.push_back("APPROXIMATED: " + std::to_string(c.approximated_arcs) +
                    " elliptical arcs / circle quarters were replaced by cubic Béziers "
                    "(--arcs-to-cubics); the meshed domain is not the drawing's exact domain");
  if (c.dropped_zero_length > 0) notes.push_back("dropped " + count_of(c.dropped_zero_length, "zero-length segment"));
  return notes;
}

}  // namespace certmesh::io::svg_detail
