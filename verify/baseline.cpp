#include "verify/baseline.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "core/number_format.hpp"
#include "io/text_wrap.hpp"

namespace vac::verify {
namespace {

constexpr double figure_tolerance = 1e-9;  // relative, per point

double number_of(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; }  // null: non-finite

bool same(double a, double b, double tolerance) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (std::isinf(a) || std::isinf(b)) return a == b;
  return std::fabs(a - b) <= tolerance;
}

}  // namespace

bool BaselineComparison::drifted() const {
  for (const Drift& d : drifts)
    if (!d.timing) return true;
  return false;
}

BaselineComparison compare_with_baseline(const VerificationRun& run, const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("--baseline " + file.string() + ": cannot open it");
  nlohmann::json base;
  try {
    base = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--baseline " + file.string() + ": not JSON (" + e.what() + ")");
  }
  if (!base.is_object() || !base.contains("results") || !base["results"].is_array() || !base.contains("figures"))
    throw InputError("--baseline " + file.string() + ": not a verify report.json (no results and figures)");
  BaselineComparison c;
  c.baseline = file;
  std::map<std::pair<std::string, std::string>, const nlohmann::json*> old_results;
  for (const auto& r : base["results"])
    if (r.is_object() && r.contains("scenario") && r.contains("item"))
      old_results[{r["scenario"].get<std::string>(), r["item"].get<std::string>()}] = &r;
  std::map<std::pair<std::string, std::string>, bool> seen;
  for (const CheckResult& r : run.results) {
    const std::pair key{r.scenario, r.item};
    seen[key] = true;
    const auto it = old_results.find(key);
    if (it == old_results.end()) {
      c.drifts.push_back({r.scenario + ": " + r.item, NAN, r.got, r.tolerance, true, "new in this run"});
      continue;
    }
    ++c.compared_results;
    const double old_value = number_of((*it->second)["computed"]);
    // A one-sided check (holds when computed > reference) has no width: its verdict is what counts.
    const bool moved =
        r.above ? (old_value > r.expected) != (r.got > r.expected) : !same(old_value, r.got, r.tolerance);
    if (moved) c.drifts.push_back({r.scenario + ": " + r.item, old_value, r.got, r.tolerance, r.timing, ""});
  }
  for (const auto& [key, r] : old_results)
    if (!seen.count(key))
      c.drifts.push_back(
          {key.first + ": " + key.second, number_of((*r)["computed"]), NAN, 0, false, "missing in this run"});
  std::map<std::string, const nlohmann::json*> old_figures;
  for (const auto& f : base["figures"])
    if (f.is_object() && f.contains("name")) old_figures[f["name"].get<std::string>()] = &f;
  for (const io::PlotFigure& f : run.figures) {
    const auto it = old_figures.find(f.name);
    if (it == old_figures.end()) continue;  // a new figure: nothing to compare
    const bool timing = f.timing || it->second->value("timing", false);
    for (const io::PlotSeries& s : f.series) {
      const nlohmann::json* old_series = nullptr;
      for (const auto& os : (*it->second)["series"])
        if (os.value("label", "") == s.label) old_series = &os;
      if (!old_series) continue;
      for (const char* axis : {"x", "y"}) {
        const std::vector<double>& now = axis[0] == 'x' ? s.x : s.y;
        const auto& then = (*old_series)[axis];
        if (then.size() != now.size()) {
          c.drifts.push_back({f.name + ": " + s.label + " (" + axis + ")", static_cast<double>(then.size()),
                              static_cast<double>(now.size()), 0, timing, "a different number of points"});
          continue;
        }
        for (std::size_t k = 0; k < now.size(); ++k) {
          ++c.compared_points;
          const double old_value = number_of(then[k]);
          if (!same(old_value, now[k], figure_tolerance * std::max(std::fabs(old_value), std::fabs(now[k])))) {
            c.drifts.push_back({f.name + ": " + s.label + " (" + axis + "[" + std::to_string(k) + "])", old_value,
                                now[k], figure_tolerance * std::fabs(old_value), timing, ""});
            break;  // one point per series names the drift
          }
        }
      }
    }
  }
  return c;
}

void print_comparison(const BaselineComparison& c, std::ostream& out) {
  std::size_t drift = 0, timing = 0;
  for (const Drift& d : c.drifts) {
    (d.timing ? timing : drift) += 1;
    const std::string head = d.timing ? "timing (reported only)" : "DRIFT";
    if (!d.remark.empty()) {
      out << io::wrapped(head + ": " + d.what + ": " + d.remark, io::terminal_width, "    ", 2);
      continue;
    }
    out << io::wrapped(head + ": " + d.what + ": old " + significant(d.old_value, 10) + ", new " +
                           significant(d.new_value, 10) + ", difference " + significant(d.new_value - d.old_value, 3) +
                           " (tolerance " + significant(d.tolerance, 3) + ")",
                       io::terminal_width, "    ", 2);
  }
  out << io::wrapped("baseline " + c.baseline.string() + ": " + std::to_string(c.compared_results) + " results and " +
                     std::to_string(c.compared_points) + " figure points compared")
      << count_of(drift, "drift", "drifts") << ", " << count_of(timing, "timing difference", "timing differences")
      << " (reported only)\n";
}

}  // namespace vac::verify
