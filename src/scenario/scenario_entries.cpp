#include "scenario/scenario_entries.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "diag/edit_distance.hpp"

namespace iinv::sim {

namespace {

enum class Dimension { length, mass, angle, time, force, plain, count, name };

const char* dimension_units(Dimension d) {
  switch (d) {
    case Dimension::length: return "a length (mm, cm, m)";
    case Dimension::mass: return "a mass (g, kg)";
    case Dimension::angle: return "an angle (deg, rad)";
    case Dimension::time: return "a time (ms, s)";
    case Dimension::force: return "a force (N)";
    case Dimension::plain: return "a plain number";
    case Dimension::count: return "a whole number";
    case Dimension::name: return "a name";
  }
  return "";
}

bool unit_fits(Dimension d, const std::string& unit) {
  switch (d) {
    case Dimension::length: return unit == "mm" || unit == "cm" || unit == "m" || unit == "um";
    case Dimension::mass: return unit == "g" || unit == "kg";
    case Dimension::angle: return unit == "deg" || unit == "rad";
    case Dimension::time: return unit == "ms" || unit == "s";
    case Dimension::force: return unit == "N" || unit == "uN";
    case Dimension::plain:
    case Dimension::count: return unit.empty();
    case Dimension::name: return false;
  }
  return false;
}

struct KeyRule {
  Dimension dimension;
  double low;
  double high;
  bool allow_range;            // a `LOW .. HIGH` value is accepted
  bool unit_optional = false;  // a bare number is taken in SI units (angles: radians)
};

class Reader {
 public:
  Reader(ScenarioOverrides& out, diag::Diagnostics& diags, const ScenarioOverrides* under) : out_(out), diags_(diags) {
    if (under) under->apply_to(s_);
  }

  bool apply(const ast::ScenarioEntry& entry) {
    const std::string& key = entry.key.text;
    auto it = handlers().find(key);
    if (it == handlers().end()) {
      std::vector<std::string> candidates;
      for (const auto& info : scenario_keys()) candidates.emplace_back(info.key);
      auto& d = diags_.error(entry.key.span, "E0901", "unknown scenario key '" + key + "'");
      if (auto near = diag::closest_name(key, candidates)) d.help = "did you mean '" + *near + "'?";
      else d.help = "the keys are listed in docs/simulator.md, \"Scenario keys\"";
      return false;
    }
    return it->second(*this, entry);
  }

 private:
  using Handler = std::function<bool(Reader&, const ast::ScenarioEntry&)>;

  bool one_value(const ast::ScenarioEntry& entry, const KeyRule* rule = nullptr) {
    if (entry.values.size() == 1) return true;
    if (rule && spelt_out_unit(entry, *rule)) return false;
    diags_.error(entry.span, "E0902",
                 "scenario key '" + entry.key.text + "' takes one value, got " + std::to_string(entry.values.size()));
    return false;
  }

  // `goal 90 degrees;` reads as a number and a name: say that the name was meant as a unit, and which.
  bool spelt_out_unit(const ast::ScenarioEntry& entry, const KeyRule& rule) {
    if (entry.values.size() != 2 || entry.values[0].kind != ast::ScenarioValue::Kind::number ||
        !entry.values[0].low.unit.empty() || entry.values[1].kind != ast::ScenarioValue::Kind::name) {
      return false;
    }
    const std::string& word = entry.values[1].name.text;
    const std::optional<std::string> unit = unit_spelt_out(word);
    if (example_unit(rule).empty()) return false;  // a key without units: not a unit mistake
    auto& d = diags_.error(entry.values[1].span, "E0903",
                           "scenario key '" + entry.key.text + "' takes " + dimension_units(rule.dimension) + "; '" +
                               word + "' is not one of them");
    const std::string meant = unit && unit_fits(rule.dimension, *unit) ? *unit : example_unit(rule);
    d.help =
        "units are written short: '" + entry.key.text + " " + number(entry.values[0].low.written) + " " + meant + ";'";
    return true;
  }

  // The short unit a spelt-out one means (`degrees` is `deg`), if it is one.
  static std::optional<std::string> unit_spelt_out(const std::string& word) {
    static const std::map<std::string, std::string> spelt = {{"degree", "deg"},
                                                             {"degrees", "deg"},
                                                             {"radian", "rad"},
                                                             {"radians", "rad"},
                                                             {"meter", "m"},
                                                             {"meters", "m"},
                                                             {"metre", "m"},
                                                             {"metres", "m"},
                                                             {"centimeter", "cm"},
                                                             {"centimeters", "cm"},
                                                             {"centimetre", "cm"},
                                                             {"centimetres", "cm"},
                                                             {"millimeter", "mm"},
                                                             {"millimeters", "mm"},
                                                             {"millimetre", "mm"},
                                                             {"millimetres", "mm"},
                                                             {"gram", "g"},
                                                             {"grams", "g"},
                                                             {"kilogram", "kg"},
                                                             {"kilograms", "kg"},
                                                             {"kgs", "kg"},
                                                             {"second", "s"},
                                                             {"seconds", "s"},
                                                             {"sec", "s"},
                                                             {"secs", "s"},
                                                             {"millisecond", "ms"},
                                                             {"milliseconds", "ms"},
                                                             {"msec", "ms"},
                                                             {"newton", "N"},
                                                             {"newtons", "N"},
                                                             {"n", "N"}};
    auto it = spelt.find(word);
    if (it == spelt.end()) return std::nullopt;
    return it->second;
  }

  bool check_quantity(const ast::ScenarioEntry& entry, const ast::Quantity& q, const KeyRule& rule) {
    const bool unit_ok = q.unit.empty() ? (rule.unit_optional || rule.dimension == Dimension::plain ||
                                           rule.dimension == Dimension::count)
                                        : unit_fits(rule.dimension, q.unit);
    if (!unit_ok) {
      auto& d = diags_.error(q.span, "E0903",
                             "scenario key '" + entry.key.text + "' takes " + dimension_units(rule.dimension) +
                                 (q.unit.empty() ? ", got a number without unit" : ", got unit '" + q.unit + "'"));
      d.help = "write the unit, e.g. '" + entry.key.text + " " + example(rule) + ";'";
      return false;
    }
    if (rule.dimension == Dimension::count && q.value != std::floor(q.value)) {
      diags_.error(q.span, "E0904", "scenario key '" + entry.key.text + "' takes a whole number");
      return false;
    }
    if (!(q.value >= rule.low && q.value <= rule.high)) {
      auto& d = diags_.error(q.span, "E0904", "scenario key '" + entry.key.text + "' is out of range");
      d.help = "allowed: " + range_text(rule) + " (SI units after conversion)";
      return false;
    }
    return true;
  }

  static std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
  }
  static std::string range_text(const KeyRule& rule) { return number(rule.low) + " .. " + number(rule.high); }
  static std::string example_unit(const KeyRule& rule) {
    const std::string e = example(rule);
    const auto space = e.find(' ');
    return space == std::string::npos ? "" : e.substr(space + 1);
  }
  static std::string example(const KeyRule& rule) {
    switch (rule.dimension) {
      case Dimension::length: return "30 cm";
      case Dimension::mass: return "3 kg";
      case Dimension::angle: return "90 deg";
      case Dimension::time: return "2 ms";
      case Dimension::force: return "15 N";
      default: return "1";
    }
  }

  bool read_number(const ast::ScenarioEntry& entry, const KeyRule& rule, double& out) {
    if (!one_value(entry, &rule)) return false;
    const ast::ScenarioValue& v = entry.values[0];
    if (v.kind != ast::ScenarioValue::Kind::number) {
      diags_.error(v.span, "E0902",
                   "scenario key '" + entry.key.text + "' takes " + dimension_units(rule.dimension) +
                       (v.kind == ast::ScenarioValue::Kind::range ? ", not a range" : ""));
      return false;
    }
    if (!check_quantity(entry, v.low, rule)) return false;
    out = v.low.value;
    return true;
  }

  bool read_range(const ast::ScenarioEntry& entry, const KeyRule& rule, UniformRange& out) {
    if (!one_value(entry, &rule)) return false;
    const ast::ScenarioValue& v = entry.values[0];
    if (v.kind == ast::ScenarioValue::Kind::number) {
      if (!check_quantity(entry, v.low, rule)) return false;
      out = {v.low.value, v.low.value};
      return true;
    }
    if (v.kind != ast::ScenarioValue::Kind::range) {
      diags_.error(v.span, "E0902", "scenario key '" + entry.key.text + "' takes a number or a range LOW .. HIGH");
      return false;
    }
    if (!check_quantity(entry, v.low, rule) || !check_quantity(entry, v.high, rule)) return false;
    if (v.low.value > v.high.value) {
      diags_.error(v.span, "E0904", "the range of '" + entry.key.text + "' is empty (LOW > HIGH)");
      return false;
    }
    out = {v.low.value, v.high.value};
    return true;
  }

  template <class Int>
  bool read_count(const ast::ScenarioEntry& entry, double low, double high, Int ScenarioSettings::*field) {
    double value = 0;
    if (!read_number(entry, {Dimension::count, low, high, false}, value)) return false;
    set(field, static_cast<Int>(value));
    return true;
  }

  // A checked value: kept in s_, which later entries read (epsilon's unit follows compare), and recorded
  // for whichever defaults the settings are applied to.
  template <class T>
  void set(T ScenarioSettings::*field, T value) {
    s_.*field = value;
    out_.add([field, value](ScenarioSettings& s) { s.*field = value; });
  }

  // A key whose value is one of two names, each standing for one value of the setting.
  template <class T>
  bool read_choice(const ast::ScenarioEntry& entry, T ScenarioSettings::*field, std::pair<const char*, T> first,
                   std::pair<const char*, T> second) {
    if (!one_value(entry)) return false;
    const ast::ScenarioValue& v = entry.values[0];
    if (v.kind == ast::ScenarioValue::Kind::name) {
      for (const auto& [word, value] : {first, second}) {
        if (v.name.text != word) continue;
        set(field, value);
        return true;
      }
    }
    auto& d = diags_.error(
        v.span, "E0902", "scenario key '" + entry.key.text + "' takes '" + first.first + "' or '" + second.first + "'");
    if (v.kind == ast::ScenarioValue::Kind::name)
      if (auto near = diag::closest_name(v.name.text, {first.first, second.first}))
        d.help = "did you mean '" + *near + "'?";
    return false;
  }

  bool read_goal_for(const ast::ScenarioEntry& entry) {
    if (entry.values.size() != 2 || entry.values[0].kind != ast::ScenarioValue::Kind::name ||
        entry.values[1].kind != ast::ScenarioValue::Kind::number) {
      diags_.error(entry.span, "E0902", "scenario key 'goal-for' takes a protocol name and an angle");
      return false;
    }
    if (!check_quantity(entry, entry.values[1].low, {Dimension::angle, -6.2832, 6.2832, false})) return false;
    const std::string protocol = entry.values[0].name.text;
    const double goal = entry.values[1].low.value;
    s_.goal_for[protocol] = goal;
    out_.add([protocol, goal](ScenarioSettings& s) { s.goal_for[protocol] = goal; });
    return true;
  }

  // epsilon's unit follows `compare`: an angle for theta, a length for pose (checked by the caller after
  // every entry, since `compare` may come later).
  bool read_epsilon(const ast::ScenarioEntry& entry) {
    if (!one_value(entry)) return false;
    const ast::ScenarioValue& v = entry.values[0];
    if (v.kind != ast::ScenarioValue::Kind::number) {
      diags_.error(v.span, "E0902", "scenario key 'epsilon' takes a number with unit");
      return false;
    }
    epsilon_ = v.low;
    epsilon_entry_ = entry;
    return true;
  }

 public:
  bool finish() {
    if (!epsilon_) return true;
    const bool theta = s_.compare == CompareCoordinates::theta;
    const KeyRule rule =
        theta ? KeyRule{Dimension::angle, 1e-6, 3.15, false} : KeyRule{Dimension::length, 1e-6, 10.0, false};
    if (!check_quantity(epsilon_entry_, *epsilon_, rule)) return false;
    set(&ScenarioSettings::epsilon, epsilon_->value);
    return true;
  }

 private:
  static const std::map<std::string, Handler>& handlers() {
    static const std::map<std::string, Handler> table = [] {
      std::map<std::string, Handler> h;
      auto number = [](double ScenarioSettings::*field, KeyRule rule) {
        return [field, rule](Reader& r, const ast::ScenarioEntry& e) {
          double value = 0;
          if (!r.read_number(e, rule, value)) return false;
          r.set(field, value);
          return true;
        };
      };
      auto count = [](auto field, double low, double high) {
        return [field, low, high](Reader& r, const ast::ScenarioEntry& e) { return r.read_count(e, low, high, field); };
      };
      auto range = [](UniformRange ScenarioSettings::*field, KeyRule rule) {
        return [field, rule](Reader& r, const ast::ScenarioEntry& e) {
          UniformRange value;
          if (!r.read_range(e, rule, value)) return false;
          r.set(field, value);
          return true;
        };
      };
      h["object-length"] = number(&ScenarioSettings::object_length, {Dimension::length, 0.05, 2.0, false});
      h["object-width"] = number(&ScenarioSettings::object_width, {Dimension::length, 0.05, 2.0, false});
      h["object-mass"] = number(&ScenarioSettings::object_mass, {Dimension::mass, 0.1, 10.0, false});
      h["symmetry"] = count(&ScenarioSettings::symmetry, 1, 8);
      h["floor-friction"] = range(&ScenarioSettings::floor_friction, {Dimension::plain, 0.05, 1.5, true});
      h["contact-friction"] = range(&ScenarioSettings::contact_friction, {Dimension::plain, 0.0, 1.5, true});
      h["placement-noise"] = number(&ScenarioSettings::placement_noise, {Dimension::length, 0.0, 0.3, false});
      h["heading-noise"] = number(&ScenarioSettings::heading_noise, {Dimension::angle, 0.0, 0.8, false});
      h["orientation-noise"] = number(&ScenarioSettings::orientation_noise, {Dimension::angle, 0.0, 0.8, false});
      h["sonar-noise"] = number(&ScenarioSettings::sonar_noise, {Dimension::length, 0.0, 0.1, false});
      h["odometry-noise"] = number(&ScenarioSettings::odometry_noise, {Dimension::plain, 0.0, 0.2, false});
      h["backdrive-force"] = number(&ScenarioSettings::backdrive_force, {Dimension::force, 0.0, 25.0, false});
      h["traction"] = [](Reader& r, const ast::ScenarioEntry& e) {
        return r.read_choice(e, &ScenarioSettings::traction, {"ideal", WheelTraction::ideal},
                             {"coulomb", WheelTraction::coulomb});
      };
      h["wheel-friction"] = number(&ScenarioSettings::wheel_friction, {Dimension::plain, 0.05, 1.5, false});
      h["robot-mass"] = number(&ScenarioSettings::robot_mass, {Dimension::mass, 0.5, 100.0, false});
      h["drive-force"] = number(&ScenarioSettings::drive_force, {Dimension::force, 1.0, 500.0, false});
      h["drive-free-speed"] = number(&ScenarioSettings::drive_free_speed, {Dimension::plain, 0.0, 10.0, false});
      h["cornering-stiffness"] = number(&ScenarioSettings::cornering_stiffness, {Dimension::plain, 0.0, 50.0, false});
      h["tyre-relaxation-length"] =
          number(&ScenarioSettings::relaxation_length, {Dimension::length, 0.005, 0.5, false});
      h["stray-tolerance"] = number(&ScenarioSettings::stray_tolerance, {Dimension::length, 0.01, 2.0, false});
      h["slip-limit"] = number(&ScenarioSettings::slip_limit, {Dimension::length, 0.001, 1.0, false});
      h["goal"] = number(&ScenarioSettings::goal, {Dimension::angle, -6.2832, 6.2832, false});
      h["goal-for"] = [](Reader& r, const ast::ScenarioEntry& e) { return r.read_goal_for(e); };
      h["goal-tolerance"] = number(&ScenarioSettings::goal_tolerance, {Dimension::angle, 0.001, 0.8, false});
      h["trials"] = count(&ScenarioSettings::trials, 1, 100000);
      h["seed"] = count(&ScenarioSettings::seed, 0, 9.0e15);
      h["time-step"] = number(&ScenarioSettings::time_step, {Dimension::time, 0.0005, 0.01, false});
      h["time-limit"] = number(&ScenarioSettings::time_limit, {Dimension::time, 0.1, 3600.0, false});
      h["settle-tolerance"] = number(&ScenarioSettings::settle_tolerance, {Dimension::length, 1e-6, 0.1, false});
      h["settle-window"] = number(&ScenarioSettings::settle_window, {Dimension::time, 0.05, 60.0, false});
      h["compare"] = [](Reader& r, const ast::ScenarioEntry& e) {
        return r.read_choice(e, &ScenarioSettings::compare, {"theta", CompareCoordinates::theta},
                             {"pose", CompareCoordinates::pose});
      };
      h["epsilon"] = [](Reader& r, const ast::ScenarioEntry& e) { return r.read_epsilon(e); };
      h["bootstrap-resamples"] = count(&ScenarioSettings::bootstrap_resamples, 100, 100000);
      h["permutations"] = count(&ScenarioSettings::permutations, 99, 100000);
      h["confidence"] = number(&ScenarioSettings::confidence, {Dimension::plain, 0.5, 0.999, false});
      h["success-margin"] = number(&ScenarioSettings::success_margin, {Dimension::plain, 0.01, 1.0, false});
      h["power"] = number(&ScenarioSettings::power, {Dimension::plain, 0.5, 0.99, false});
      h["design-success"] = number(&ScenarioSettings::design_success, {Dimension::plain, 0.05, 1.0, false});
      h["max-trials"] = count(&ScenarioSettings::max_trials, 1, 100000);
      return h;
    }();
    return table;
  }

  ScenarioSettings s_;  // the defaults with every checked entry so far
  ScenarioOverrides& out_;
  diag::Diagnostics& diags_;
  std::optional<ast::Quantity> epsilon_;
  ast::ScenarioEntry epsilon_entry_;
};

}  // namespace

bool lower_scenario_entries(const std::vector<ast::ScenarioEntry>& entries, diag::Diagnostics& diags,
                            ScenarioOverrides& out, const ScenarioOverrides* under) {
  Reader reader(out, diags, under);
  bool ok = true;
  for (const auto& entry : entries) ok = reader.apply(entry) && ok;
  return reader.finish() && ok;
}

}  // namespace iinv::sim
