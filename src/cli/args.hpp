// src/cli/args.hpp — small exact-value argument parsing shared by the subcommands.
//
// Options are "--name VALUE" or "--name=VALUE"; flags are "--name"; everything else is
// positional. Numbers are parsed exactly (exact/decimal.hpp: "0.5", "1/2", "1e-3").
// Every problem throws UsageError naming the option, which commands turn into exit code 2.
#pragma once

#include "certmesh/exact/decimal.hpp"
#include "certmesh/exact/number.hpp"

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace certmesh::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // value_options: options that take a value (may repeat); flag_options: flags.
  Args(const std::vector<std::string>& args, const std::set<std::string>& value_options,
       const std::set<std::string>& flag_options) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a.size() > 1 && a[0] == '-' && a != "-") {
        std::string name = a, value;
        bool has_value = false;
        if (auto eq = a.find('='); eq != std::string::npos) {
          name = a.substr(0, eq);
          value = a.substr(eq + 1);
          has_value = true;
        }
        if (flag_options.count(name)) {
          if (has_value) throw UsageError("option " + name + " takes no value");
          flags_.insert(name);
        } else if (value_options.count(name)) {
          if (!has_value) {
            if (i + 1 >= args.size()) throw UsageError("option " + name + " needs a value");
            value = args[++i];
          }
          values_[name].push_back(value);
        } else {
          throw UsageError("unknown option " + name);
        }
      } else {
        positional_.push_back(a);
      }
    }
  }

  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  const std::vector<std::string>& positional() const { return positional_; }
  std::vector<std::string> all(const std::string& name) const {
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
  }
  std::optional<std::string> value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    if (it->second.size() > 1) throw UsageError("option " + name + " given more than once");
    return it->second.front();
  }
  std::optional<Rational> rational(const std::string& name) const {
    auto v = value(name);
    if (!v) return std::nullopt;
    try {
      return parse_rational(*v);
    } catch (const std::exception& e) {
      throw UsageError("option " + name + ": " + e.what());
    }
  }
  std::optional<long long> integer(const std::string& name, long long lo, long long hi) const {
    auto r = rational(name);
    if (!r) return std::nullopt;
    if (denominator_of(*r) != 1 || *r < lo || *r > hi)
      throw UsageError("option " + name + " needs a whole number in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "], got " + *value(name));
    return numerator_of(*r).convert_to<long long>();
  }

 private:
  std::set<std::string> flags_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

}  // namespace certmesh::cli
