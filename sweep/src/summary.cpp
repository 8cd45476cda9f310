#include "survplan/sweep/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <map>
#include <tuple>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/registry/registry.hpp"

namespace survplan::sweep {
namespace {

std::string setting_key(const std::string& instance, const std::string& config, const std::string& rho,
                        const std::string& delta) {
  return instance + '\x1f' + config + '\x1f' + rho + '\x1f' + delta;
}

}  // namespace

std::vector<SettingSummary> summarise(const std::vector<TrialRecord>& records) {
  std::vector<SettingSummary> out;
  std::map<std::string, std::size_t> index;
  std::set<std::string> seen;
  std::vector<std::vector<double>> tte, length, cpu;
  for (const auto& r : records) {
    const std::string rho = r.rho ? format_number(*r.rho) : "", delta = format_number(r.delta);
    const auto key = setting_key(r.instance, r.config, rho, delta);
    auto [it, added] = index.emplace(key, out.size());
    if (added) {
      SettingSummary setting;
      setting.instance = r.instance, setting.solver = r.solver, setting.config = r.config;
      setting.rho = rho, setting.delta = delta;
      out.push_back(std::move(setting));
      tte.emplace_back();
      length.emplace_back();
      cpu.emplace_back();
    }
    SettingSummary& s = out[it->second];
    if (!seen.insert(trial_key(r)).second) {
      ++s.duplicates;
      continue;
    }
    ++s.trials;
    if (r.status == "error") ++s.errors;
    if (!r.feasible) continue;
    ++s.feasible;
    tte[it->second].push_back(*r.tte_s);
    length[it->second].push_back(*r.length_m);
    cpu[it->second].push_back(*r.cpu_s);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (tte[i].empty()) continue;
    out[i].mean_tte_s = mean(tte[i]);
    out[i].mean_tte_interval = bootstrap_interval(tte[i], Statistic::Mean);
    out[i].median_tte_s = median(tte[i]);
    out[i].q1_tte_s = quantile(tte[i], 0.25);
    out[i].q3_tte_s = quantile(tte[i], 0.75);
    out[i].best_tte_s = *std::min_element(tte[i].begin(), tte[i].end());
    out[i].mean_length_m = mean(length[i]);
    auto& c = cpu[i];
    std::sort(c.begin(), c.end());
    out[i].median_cpu_s = c.size() % 2 ? c[c.size() / 2] : 0.5 * (c[c.size() / 2 - 1] + c[c.size() / 2]);
  }
  // Rows arrive in order of completion; the table goes by instance, delta and rho (as numbers), then solver in the
  // registry's order (som-bezier first), then configuration label: the same table however the trials interleaved.
  const auto names = solver_names();
  const auto rank = [&](const SettingSummary& x) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), x.solver) - names.begin());
  };
  const auto number = [](const std::string& v) { return v.empty() ? -1.0 : parse_number(v, "summary"); };
  std::stable_sort(out.begin(), out.end(), [&](const SettingSummary& a, const SettingSummary& b) {
    return std::make_tuple(a.instance, number(a.delta), number(a.rho), rank(a), a.config) <
           std::make_tuple(b.instance, number(b.delta), number(b.rho), rank(b), b.config);
  });
  return out;
}

void attach_bounds(std::vector<SettingSummary>& settings, const std::vector<BoundRecord>& bounds) {
  for (auto& s : settings)
    for (const auto& b : bounds)
      if (b.instance == s.instance && format_number(b.delta) == s.delta) {
        s.tte_lb_s = std::max(s.tte_lb_s.value_or(0.0), b.tte_lb_s);
        if (b.flight_time_lb_s) s.flight_time_lb_s = std::max(s.flight_time_lb_s.value_or(0.0), *b.flight_time_lb_s);
      }
}

std::string format_summary(const std::vector<SettingSummary>& settings) {
  const bool bounds = std::any_of(settings.begin(), settings.end(), [](const auto& s) { return s.tte_lb_s.has_value(); });
  const bool flight = std::any_of(settings.begin(), settings.end(),
                                  [](const auto& s) { return s.flight_time_lb_s.has_value(); });
  std::size_t width = 16;  // the configuration column fits the longest label
  for (const auto& s : settings) width = std::max(width, s.config.size());
  std::string out = fmt::format("{:<16} {:<{}} {:>5} {:>6} {:>9} {:>10} {:>19} {:>10} {:>19} {:>10} {:>11} {:>10}",
                                "instance", "solver", width, "rho", "delta", "feasible", "mean TTE", "95 % CI of mean",
                                "median", "quartiles", "best TTE", "mean length", "median CPU");
  if (bounds) out += fmt::format(" {:>10} {:>8}", "TTE bound", "gap");
  if (flight) out += fmt::format(" {:>11} {:>8}", "time bound", "gap");
  out += "\n";
  for (const auto& s : settings) {
    const std::string feasible = fmt::format("{}/{}", s.feasible, s.trials);
    if (s.feasible == 0) {
      out += fmt::format("{:<16} {:<{}} {:>5} {:>6} {:>9} {:>10}\n", s.instance, s.config, width,
                         s.rho.empty() ? "-" : s.rho, s.delta, feasible, "none feasible");
      continue;
    }
    out += fmt::format("{:<16} {:<{}} {:>5} {:>6} {:>9} {:>8.2f} s {:>19} {:>8.2f} s {:>19} {:>8.2f} s {:>9.1f} m {:>8.3f} s",
                       s.instance, s.config, width, s.rho.empty() ? "-" : s.rho, s.delta, feasible, s.mean_tte_s,
                       fmt::format("[{:.2f}, {:.2f}]", s.mean_tte_interval.lo, s.mean_tte_interval.hi),
                       s.median_tte_s, fmt::format("{:.2f} - {:.2f}", s.q1_tte_s, s.q3_tte_s), s.best_tte_s,
                       s.mean_length_m, s.median_cpu_s);
    if (bounds) out += s.tte_lb_s ? fmt::format(" {:>8.2f} s {:>7.1f} %", *s.tte_lb_s, 100.0 * s.gap())
                                  : fmt::format(" {:>10} {:>8}", "-", "-");
    if (flight && s.flight_time_lb_s)
      out += fmt::format(" {:>9.2f} s {:>7.1f} %", *s.flight_time_lb_s, 100.0 * s.gap(s.flight_time_lb_s));
    out += "\n";
  }
  return out;
}

std::string format_summary_csv(const std::vector<SettingSummary>& settings) {
  std::string out = "instance,solver,config,rho,delta,trials,feasible,mean_tte_s,mean_tte_ci_lo,mean_tte_ci_hi,"
                    "median_tte_s,q1_tte_s,q3_tte_s,best_tte_s,mean_length_m,median_cpu_s,tte_lb_s,flight_time_lb_s\n";
  for (const auto& s : settings) {
    const bool any = s.feasible > 0;
    const auto value = [&](double x) { return any ? format_number(x) : std::string(); };
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", s.instance, s.solver, s.config, s.rho,
                       s.delta, s.trials, s.feasible, value(s.mean_tte_s), value(s.mean_tte_interval.lo),
                       value(s.mean_tte_interval.hi), value(s.median_tte_s), value(s.q1_tte_s), value(s.q3_tte_s),
                       value(s.best_tte_s), value(s.mean_length_m), value(s.median_cpu_s),
                       s.tte_lb_s ? format_number(*s.tte_lb_s) : "",
                       s.flight_time_lb_s ? format_number(*s.flight_time_lb_s) : "");
  }
  return out;
}

std::vector<Comparison> compare_versus(const std::vector<TrialRecord>& records,
                                       const std::vector<SettingSummary>& settings, const std::string& reference) {
  // The reference: a configuration label, else a solver with exactly one configuration.
  std::set<std::string> configs, of_solver;
  for (const auto& s : settings) {
    configs.insert(s.config);
    if (s.solver == reference) of_solver.insert(s.config);
  }
  std::string label = reference;
  if (!configs.count(reference)) {
    if (of_solver.empty()) {
      std::string have;
      for (const auto& c : configs) have += (have.empty() ? "" : ", ") + c;
      throw InputError(fmt::format("--versus {}: no solver or configuration of that name in the results (they hold "
                                   "{})", reference, have));
    }
    if (of_solver.size() > 1) {
      std::string have;
      for (const auto& c : of_solver) have += (have.empty() ? "" : ", ") + c;
      throw InputError(fmt::format("--versus {}: the results hold several configurations of it ({}); name one",
                                   reference, have));
    }
    label = *of_solver.begin();
  }
  // Each setting's feasible TTE by seed; a trial seen twice counts once, as in summarise.
  std::map<std::string, std::map<std::uint64_t, double>> by_seed;
  std::set<std::string> seen;
  for (const auto& r : records) {
    if (!seen.insert(trial_key(r)).second || !r.feasible) continue;
    const std::string rho = r.rho ? format_number(*r.rho) : "";
    by_seed[setting_key(r.instance, r.config, rho, format_number(r.delta))].emplace(r.seed, *r.tte_s);
  }
  std::vector<Comparison> out;
  for (const auto& ref : settings) {
    if (ref.config != label) continue;
    const auto& mine = by_seed[setting_key(ref.instance, ref.config, ref.rho, ref.delta)];
    for (const auto& other : settings) {
      if (other.instance != ref.instance || other.delta != ref.delta || other.config == label) continue;
      Comparison c;
      c.instance = ref.instance, c.delta = ref.delta;
      c.reference = ref.config, c.reference_rho = ref.rho, c.other = other.config, c.other_rho = other.rho;
      std::vector<double> d;
      for (const auto& [seed, tte] : by_seed[setting_key(other.instance, other.config, other.rho, other.delta)]) {
        const auto it = mine.find(seed);
        if (it == mine.end()) continue;
        d.push_back(tte - it->second);
        (d.back() > 0.0 ? c.wins : d.back() < 0.0 ? c.losses : c.ties) += 1;
      }
      c.pairs = d.size();
      if (d.empty()) continue;
      c.median_difference_s = median(d);
      c.difference_interval = bootstrap_interval(d, Statistic::Median);
      c.test = wilcoxon_signed_rank(d);
      out.push_back(std::move(c));
    }
  }
  std::vector<double> p;
  for (const auto& c : out) p.push_back(c.test.p);
  const std::vector<double> adjusted = holm_adjusted(p);
  for (std::size_t i = 0; i < out.size(); ++i) out[i].holm_p = adjusted[i];
  return out;
}

std::string format_comparisons(const std::vector<Comparison>& comparisons) {
  if (comparisons.empty()) return "no setting shares an instance, delta and seed with the reference\n";
  std::size_t width = 16;
  for (const auto& c : comparisons) width = std::max({width, c.other.size(), c.reference.size()});
  std::string out = fmt::format("{:<16} {:>6} {:<{}} {:>5} {:<{}} {:>5} {:>5} {:>12} {:>11} {:>21} {:>10} {:>10}\n",
                                "instance", "delta", "reference", width, "rho", "versus", width, "rho", "pairs",
                                "win/tie/loss", "median diff", "95 % CI", "p", "p (Holm)");
  for (const auto& c : comparisons)
    out += fmt::format("{:<16} {:>6} {:<{}} {:>5} {:<{}} {:>5} {:>5} {:>12} {:>9.2f} s {:>21} {:>10.3g} {:>10.3g}\n",
                       c.instance, c.delta, c.reference, width, c.reference_rho.empty() ? "-" : c.reference_rho,
                       c.other, width, c.other_rho.empty() ? "-" : c.other_rho, c.pairs,
                       fmt::format("{}/{}/{}", c.wins, c.ties, c.losses), c.median_difference_s,
                       fmt::format("[{:.2f}, {:.2f}] s", c.difference_interval.lo, c.difference_interval.hi),
                       c.test.p, c.holm_p);
  out += "median diff: the versus setting's TTE less the reference's on the same seed (positive: the reference is "
         "faster); win/tie/loss: the reference faster, equal, slower; p: two-sided Wilcoxon signed-rank test, Holm-"
         "adjusted over the table's comparisons\n";
  return out;
}

std::string format_comparisons_csv(const std::vector<Comparison>& comparisons) {
  std::string out = "instance,delta,reference,reference_rho,versus,versus_rho,pairs,wins,ties,losses,"
                    "median_difference_s,difference_ci_lo,difference_ci_hi,nonzero,statistic,exact,p,holm_p\n";
  for (const auto& c : comparisons)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", c.instance, c.delta, c.reference,
                       c.reference_rho, c.other, c.other_rho, c.pairs, c.wins, c.ties, c.losses,
                       c.median_difference_s, c.difference_interval.lo, c.difference_interval.hi, c.test.nonzero,
                       c.test.statistic, c.test.exact ? "true" : "false", c.test.p, c.holm_p);  // shortest round trip
  return out;
}

std::string format_thresholds(const std::vector<SettingSummary>& settings) {
  std::string out = "instance,config,rho,delta,mean_tte_s\n";
  for (const auto& s : settings)
    if (s.feasible > 0)
      // Rounded up, so that the run that wrote the thresholds meets them.
      out += fmt::format("{},{},{},{},{:.3f}\n", s.instance, s.config, s.rho, s.delta,
                         std::ceil(s.mean_tte_s * 1000.0) / 1000.0);
  return out;
}

std::vector<std::string> check_thresholds(const std::vector<SettingSummary>& settings,
                                          const std::string& thresholds_file, double tolerance) {
  if (!(std::isfinite(tolerance) && tolerance >= 0.0))
    throw InputError(fmt::format("--tolerance: expected a finite non-negative number, got {}", tolerance));
  std::istringstream in(read_text_file(thresholds_file, "the thresholds file"));
  std::map<std::string, const SettingSummary*> by_key;
  for (const auto& s : settings) by_key[setting_key(s.instance, s.config, s.rho, s.delta)] = &s;
  std::vector<std::string> regressions;
  std::map<std::string, std::size_t> named;  // setting -> its line
  std::string line;
  std::size_t number = 0, settings_named = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != "instance,config,rho,delta,mean_tte_s")
        throw InputError(fmt::format("{}:1: expected the header instance,config,rho,delta,mean_tte_s",
                                     thresholds_file));
      continue;
    }
    if (line.empty()) continue;
    ++settings_named;
    const auto fields = split_csv_line(line);
    double threshold = 0.0;
    try {
      if (fields.size() != 5) throw InputError("fields");
      threshold = parse_number(fields[4], "mean_tte_s");
      if (!(threshold > 0.0)) throw InputError("value");
    } catch (const InputError&) {
      throw InputError(fmt::format("{}:{}: expected 5 fields ending in a positive mean_tte_s", thresholds_file,
                                   number));
    }
    const std::string what = fmt::format("{} {} rho={} delta={}", fields[0], fields[1],
                                         fields[2].empty() ? "-" : fields[2], fields[3]);
    // A setting named twice is refused: which of its thresholds would hold? (issue #35, finding 10)
    const std::string key = setting_key(fields[0], fields[1], fields[2], fields[3]);
    if (const auto [where, added] = named.emplace(key, number); !added)
      throw InputError(fmt::format("{}:{}: {} is named again (first on line {})", thresholds_file, number, what,
                                   where->second));
    const auto it = by_key.find(key);
    if (it == by_key.end()) {
      regressions.push_back(what + ": not in the results");
      continue;
    }
    const SettingSummary& s = *it->second;
    if (s.feasible < s.trials)
      regressions.push_back(fmt::format("{}: {} of {} trials not feasible", what, s.trials - s.feasible, s.trials));
    if (s.feasible > 0 && s.mean_tte_s > threshold * (1.0 + tolerance))
      regressions.push_back(fmt::format("{}: mean TTE {:.3f} s is {:+.2f} % from the threshold {:.3f} s (allowed "
                                        "{:+.2f} %)",
                                        what, s.mean_tte_s, 100.0 * (s.mean_tte_s / threshold - 1.0), threshold,
                                        100.0 * tolerance));
  }
  // A check that checks nothing passes any results: an empty file (or a header alone) is an error, not success.
  if (settings_named == 0)
    throw InputError(fmt::format("{}: names no setting (expected the header instance,config,rho,delta,mean_tte_s "
                                 "and a line per setting)",
                                 thresholds_file));
  return regressions;
}

}  // namespace survplan::sweep
