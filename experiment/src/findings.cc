// results.csv and the statistics of results.md (report.h): Table III with bootstrap intervals per
// profile and reference (and against the truth after convergence), and the paired differences
// behind the paper's three findings.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>
#include <tuple>

#include "steadymap/experiment/report.h"
#include "steadymap/experiment/statistics.h"
#include "steadymap/formats/util/atomic_file.h"
#include "decimal.h"

namespace steadymap {
namespace fs = std::filesystem;

namespace {

std::string ci(const Interval& i) { return "[" + fixed4(i.low) + ", " + fixed4(i.high) + "]"; }

std::string fixed1(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}

std::string pvalue(double p) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", p);
  return buf;
}

using Reference = std::function<double(const RunResult&)>;

/// Runs grouped by what a paired difference keeps equal.
using PairKey = std::tuple<std::string, std::string, std::string, std::uint64_t>;
PairKey pair_key(const RunResult& r) {
  return {r.job.world, r.job.map_traversal, r.job.localization_traversal, r.job.seed};
}

/// A text field of a CSV row: as it is, or quoted (RFC 4180) when it holds a comma, a quote or a line
/// break. Traversal names come from data files and may hold commas.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

template <typename T>
void add_unique(std::vector<T>* v, const T& x) {
  if (std::find(v->begin(), v->end(), x) == v->end()) v->push_back(x);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Table III of one reference. A reference that is NaN for a run leaves the run out (after
/// convergence: the runs that did not converge); then the table says how many runs converged and
/// when, beside the ATE of those that did.
std::string table_iii(const std::vector<const RunResult*>& runs, const Reference& ate, bool after_convergence) {
  std::vector<std::string> methods, types;
  for (const RunResult* r : runs) add_unique(&methods, r->job.method), add_unique(&types, r->job.map_type);
  std::ostringstream md;
  if (after_convergence) {
    md << "| method | map | converged | convergence time: median (lowest … highest) [s] | ATE after convergence: mean | "
          "ATE var | 95 % CI of the mean |\n|---|---|---|---|---|---|---|\n";
  } else {
    md << "| method | map | n | ATE mean | ATE var | 95 % CI of the mean | converged |\n|---|---|---|---|---|---|---|\n";
  }
  for (const std::string& m : methods) {
    for (const std::string& t : types) {
      std::vector<double> v, times;
      int converged = 0, total = 0;
      for (const RunResult* r : runs) {
        if (r->job.method != m || r->job.map_type != t) continue;
        ++total, converged += r->converged;
        if (r->converged) times.push_back(r->convergence_time);
        const double x = ate(*r);
        if (!std::isnan(x)) v.push_back(x);
      }
      if (total == 0) continue;
      if (after_convergence) {
        md << "| " << m << " | " << t << " | " << converged << "/" << total << " | ";
        if (times.empty()) md << "– | ";
        else md << fixed1(median(times)) << " (" << fixed1(*std::min_element(times.begin(), times.end())) << " … "
                << fixed1(*std::max_element(times.begin(), times.end())) << ") | ";
        if (v.empty()) {
          md << "– | – | – |\n";
          continue;
        }
        const SampleSummary s = summarize(v);
        md << fixed4(s.mean) << " | " << (s.n > 1 ? fixed4(s.variance) : std::string("–")) << " | "
           << ci(bootstrap_mean_interval(v)) << " |\n";
        continue;
      }
      if (v.empty()) continue;
      const SampleSummary s = summarize(v);
      md << "| " << m << " | " << t << " | " << s.n << " | " << fixed4(s.mean) << " | " << fixed4(s.variance) << " | "
         << ci(bootstrap_mean_interval(v)) << " | " << converged << "/" << s.n << " |\n";
    }
  }
  return md.str();
}

/// a − b over the pairs where both exist, grouped by world (in the order of the pairs' keys).
std::vector<std::vector<double>> differences_by_world(const std::vector<const RunResult*>& runs, const Reference& ate,
                                                      const std::string& type_a, const std::string& method_a,
                                                      const std::string& type_b, const std::string& method_b) {
  // The map traversal is part of the key; a pair differs only in map type and method.
  // A NaN (after convergence: a run that did not converge) leaves its pair out.
  std::map<PairKey, double> a, b;
  for (const RunResult* r : runs) {
    const double x = ate(*r);
    if (std::isnan(x)) continue;
    if (r->job.map_type == type_a && r->job.method == method_a) a[pair_key(*r)] = x;
    if (r->job.map_type == type_b && r->job.method == method_b) b[pair_key(*r)] = x;
  }
  std::vector<std::vector<double>> by_world;
  std::string world;
  for (const auto& [key, x] : a) {
    const auto it = b.find(key);
    if (it == b.end()) continue;
    if (by_world.empty() || std::get<0>(key) != world) by_world.emplace_back(), world = std::get<0>(key);
    by_world.back().push_back(x - it->second);
  }
  return by_world;
}

std::vector<double> flattened(const std::vector<std::vector<double>>& by_world) {
  std::vector<double> d;
  for (const std::vector<double>& w : by_world) d.insert(d.end(), w.begin(), w.end());
  return d;
}

std::string findings(const std::vector<const RunResult*>& runs, const Reference& ate) {
  std::vector<std::string> methods, types;
  for (const RunResult* r : runs) add_unique(&methods, r->job.method), add_unique(&types, r->job.map_type);
  auto has = [](const std::vector<std::string>& v, const char* x) { return std::find(v.begin(), v.end(), x) != v.end(); };
  std::ostringstream md, over_worlds;
  md << "| finding | difference (a − b) | pairs | mean [m] | 95 % CI | a better / worse | sign test p |\n"
     << "|---|---|---|---|---|---|---|\n";
  over_worlds << "Over worlds (a claim about worlds in general): the cluster bootstrap resamples worlds, then pairs within "
                 "them; the spread is the sample SD of the per-world means; the sign test counts worlds.\n\n"
              << "| finding | difference (a − b) | worlds | mean [m] | world-level 95 % CI | world means: SD [m] | lowest … highest [m] "
                 "| worlds a better / worse | sign test p (worlds) |\n"
              << "|---|---|---|---|---|---|---|---|---|\n";
  int rows = 0;
  auto row = [&](const char* finding, const std::string& ta, const std::string& ma, const std::string& tb, const std::string& mb) {
    const std::vector<std::vector<double>> by_world = differences_by_world(runs, ate, ta, ma, tb, mb);
    const std::vector<double> d = flattened(by_world);
    if (d.empty()) return;
    ++rows;
    const PairedComparison c = compare_paired(d);
    const std::string difference = ta + " map + " + ma + " − " + tb + " map + " + mb;
    md << "| " << finding << " | " << difference << " | " << c.pairs << " | " << fixed4(c.mean) << " | " << ci(c.interval) << " | "
       << c.negative << " / " << c.positive << " | " << pvalue(c.p) << " |\n";
    const WorldComparison w = compare_over_worlds(by_world);
    over_worlds << "| " << finding << " | " << difference << " | " << w.worlds << " | " << fixed4(w.mean) << " | " << ci(w.interval)
                << " | " << fixed4(w.between_world_sd) << " | " << fixed4(w.lowest) << " … " << fixed4(w.highest) << " | "
                << w.negative << " / " << w.positive << " | " << pvalue(w.p) << " |\n";
  };
  if (has(types, "static") && has(types, "baseline")) {
    for (const std::string& m : methods) row("1: static map helps", "static", m, "baseline", m);
  }
  for (const std::string& t : types) {
    for (const std::string& m : methods) {
      if (m != "baseline" && has(methods, "baseline")) row("2: filtering helps", t, m, t, "baseline");
    }
  }
  if (has(types, "static") && has(types, "baseline") && has(methods, "combined") && has(methods, "baseline")) {
    row("3: static map + combined is best", "static", "combined", "baseline", "baseline");
  }
  if (rows == 0) {
    return "Findings: not available (a finding pairs runs that differ in map type or method only: it needs both map types, or "
           "the baseline method and another, with runs of the same world, traversals and seed).\n";
  }
  return md.str() + "\n" + over_worlds.str();
}

}  // namespace

void write_results_csv(const std::string& path, const std::vector<RunResult>& results) {
  const fs::path out = fs::path(path).parent_path();
  write_text_atomically(path, [&](std::ostream& o) {
    o << "world,localizer,map_traversal,map_type,method,loc_traversal,days,seed,ate_truth,ate_gt,rpe,converged,"
         "convergence_s,estimate,run,ate_max,wall_time\n";
    for (const RunResult& r : results) {
      const fs::path estimate = fs::path(r.job.output).parent_path() / "estimate.tum";
      o << r.job.world << "," << r.job.localizer << "," << csv_field(r.job.map_traversal) << "," << r.job.map_type << ","
        << r.job.method << "," << csv_field(r.job.localization_traversal) << "," << r.job.days_between << "," << r.job.seed << ","
        << fixed4(r.ate_rmse) << "," << fixed4(r.ate_gt) << "," << fixed4(r.rpe_rmse) << "," << (r.converged ? 1 : 0) << ","
        << fixed4(r.convergence_time) << "," << estimate.lexically_relative(out).string() << "," << r.job.id << ","
        << fixed4(r.ate_max) << "," << fixed4(r.wall_time) << "\n";
    }
  });
}

void write_cells_csv(const std::string& path, const std::vector<RunResult>& results) {
  std::vector<std::string> profiles, methods, types;
  for (const RunResult& r : results) {
    add_unique(&profiles, r.job.localizer), add_unique(&methods, r.job.method), add_unique(&types, r.job.map_type);
  }
  write_text_atomically(path, [&](std::ostream& o) {
    o << "localizer,reference,map_type,method,n,mean,variance,ci_low,ci_high\n";
    for (const std::string& p : profiles) {
      for (const char* ref : {"truth", "gt"}) {
        for (const std::string& t : types) {
          for (const std::string& m : methods) {
            std::vector<double> v;
            for (const RunResult& r : results) {
              if (r.job.localizer == p && r.job.map_type == t && r.job.method == m) v.push_back(ref[0] == 't' ? r.ate_rmse : r.ate_gt);
            }
            if (v.empty()) continue;
            const SampleSummary s = summarize(v);
            const Interval i = bootstrap_mean_interval(v);
            o << p << "," << ref << "," << t << "," << m << "," << s.n << "," << fixed4(s.mean) << "," << fixed4(s.variance) << ","
              << fixed4(i.low) << "," << fixed4(i.high) << "\n";
          }
        }
      }
    }
  });
}

std::string statistics_report(const std::vector<RunResult>& results) {
  std::vector<std::string> profiles, worlds;
  for (const RunResult& r : results) add_unique(&profiles, r.job.localizer), add_unique(&worlds, r.job.world);
  std::ostringstream md;
  md << "Worlds: " << worlds.size() << " (";
  for (std::size_t i = 0; i < worlds.size(); ++i) md << (i ? ", " : "") << worlds[i];
  md << "). Intervals: percentile bootstrap of the mean, " << kBootstrapResamples << " resamples, seed " << kBootstrapSeed
     << ", " << static_cast<int>(100 * kConfidenceLevel) << " %. Paired differences a − b over runs with the same world, "
     << "map traversal, localisation traversal and seed; negative = a has the lower ATE; sign test exact, two-sided, "
     << "ties left out. The findings' first table resamples runs (a claim about these worlds); the second resamples worlds, "
     << "then runs within them (a claim about worlds in general: use it whenever the worlds disagree).\n\n";
  struct NamedReference {
    const char* name;
    Reference ate;
    bool after_convergence;
  };
  std::vector<NamedReference> references = {
      {"truth (the simulator's exact poses, ate_truth)", [](const RunResult& r) { return r.ate_rmse; }, false},
      {"radar ground truth aligned as the maps were built (the paper's protocol, ate_gt)", [](const RunResult& r) { return r.ate_gt; },
       false},
      {"truth after convergence (the tracking phase: ATE from the convergence time on, converged runs only; findings over "
       "the pairs where both runs converged)",
       [](const RunResult& r) { return r.ate_after_convergence; }, true}};
  // Runs without the simulator's truth have one reference (ate_truth = ate_gt): one table, not two alike.
  if (std::none_of(results.begin(), results.end(), [](const RunResult& r) { return r.job.reference != r.job.reference_gt; })) {
    references = {{"ground truth as `align-gt` writes it (no simulator truth, ate_truth = ate_gt: a KITTI or PCD source's own poses, "
                   "a RobotCar drive's aligned radar ground truth)",
                   [](const RunResult& r) { return r.ate_gt; }, false}};
  }
  for (const std::string& p : profiles) {
    std::vector<const RunResult*> runs;
    for (const RunResult& r : results) {
      if (r.job.localizer == p) runs.push_back(&r);
    }
    for (const NamedReference& ref : references) {
      md << "### Profile `" << p << "`, reference: " << ref.name << "\n\n" << table_iii(runs, ref.ate, ref.after_convergence) << "\n"
         << findings(runs, ref.ate) << "\n";
    }
  }
  return md.str();
}

}  // namespace steadymap
