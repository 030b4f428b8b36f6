// wave_analysis: compare the gauges of a model run with reference gauges
// (measured data, or another model run) and print the metrics as JSON, so that
// the cases' `compare` targets and the plotting scripts use one implementation.
//
//   wave_analysis MODEL.nc (REFERENCE.nc | --text-gauge NAME[@X]=FILE ...)
//                 [--text-scale F] [--window T0 T1] [--shift S | --fit-shift MAX]
//                 [--period T] [--gauge NAME ...]
//   wave_analysis MODEL.nc --reflection NAME1 NAME2 --depth D [--window T0 T1]
//   wave_analysis --config ANALYSIS.toml   (the same options as TOML keys)
//
// The second form splits the waves at two gauges of one file into incident
// and reflected parts (Goda & Suzuki 1976; incident waves travel towards +x)
// and prints the reflection coefficient.
//
// Gauge files are CF timeSeries NetCDF (variable eta); measured gauges may
// instead be two-column text files (t [s], eta; --text-scale 0.01 for cm), one
// per --text-gauge. Gauges are paired by name, else by x within --x-tolerance. The shift moves the model later in
// time (reference(t) against model(t - shift)); --fit-shift finds one shift
// for all pairs together, minimising the mean ARMAE (analysis.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "hycoast/app.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/waves/analysis.hpp"
#include "hycoast/waves/series_files.hpp"

namespace {

using hycoast::waves::StationSeries;
using hycoast::waves::TimeSeries;
using hycoast::waves::Window;

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) continue;
    out += ch;
  }
  return out + "\"";
}

TimeSeries shifted(const TimeSeries& s, double shift) {
  TimeSeries out = s;
  for (double& t : out.time) t += shift;
  return out;
}

struct Pair {
  const StationSeries* model;
  const StationSeries* reference;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Compare model gauges with reference gauges (ARMAE, wave height ratio, phase lag); "
               "prints JSON on stdout.",
               "wave_analysis");
  std::string model_path, reference_path, variable = "eta";
  std::vector<double> window_values;
  double shift = 0.0, fit_shift = -1.0, shift_resolution = 0.0, period = 0.0, x_tolerance = 1e-3;
  std::vector<std::string> selected;
  app.add_option("model", model_path, "model gauges (CF timeSeries NetCDF)")->required()->check(CLI::ExistingFile);
  std::vector<std::string> text_gauges;
  double text_scale = 1.0;
  auto* reference_option = app.add_option("reference", reference_path,
                                          "reference gauges: measured data or a reference run (CF timeSeries NetCDF)")
                               ->check(CLI::ExistingFile);
  app.add_option("--text-gauge", text_gauges,
                 "NAME[@X]=FILE: a reference gauge as a two-column text file t [s], eta (repeatable; instead of REFERENCE)")
      ->excludes(reference_option);
  app.add_option("--text-scale", text_scale, "factor from the text gauges' eta to metres (0.01 for cm)")
      ->check(CLI::PositiveNumber);
  app.add_option("--window", window_values, "T0 T1: compare over reference times in [T0, T1] s")->expected(2);
  auto* shift_option = app.add_option("--shift", shift, "move the model later by S seconds (default 0)");
  app.add_option("--fit-shift", fit_shift, "fit one common shift in [-MAX, MAX] s for all gauges (minimum mean ARMAE)")
      ->check(CLI::PositiveNumber)->excludes(shift_option);
  app.add_option("--shift-resolution", shift_resolution, "scan step of --fit-shift, s (default: reference sampling interval)")
      ->check(CLI::PositiveNumber);
  app.add_option("--period", period, "wave period for the phase lag, s (default: zero-crossing mean period of the reference)")
      ->check(CLI::PositiveNumber);
  app.add_option("--gauge", selected, "compare only these gauges (names; repeatable)");
  double noise_band = -1.0;
  app.add_option("--noise-band", noise_band,
                 "hysteresis of the zero-crossing analysis, m (default: 2% of the reference's range per gauge; 0: classical)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--x-tolerance", x_tolerance, "pair unnamed gauges whose x differ by at most this, m")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--variable", variable, "variable to compare (default eta)");
  // Every option may also come from a TOML file (keys = long option names,
  // e.g. fit-shift = 1.0); unknown keys are errors.
  app.set_config("--config", "", "read options from a TOML file");
  app.allow_config_extras(false);
  std::string reference_variable;
  app.add_option("--reference-variable", reference_variable,
                 "the reference file's name for it, when the stages differ (SPH gauges: surface_elevation; "
                 "default: --variable)");

  std::vector<std::string> reflection_gauges;
  double depth = 0.0, gravity = 9.81, f_min = 0.0, f_max = std::numeric_limits<double>::infinity();
  auto* reflection_option = app.add_option("--reflection", reflection_gauges,
                                           "NAME1 NAME2: incident/reflected separation at these two gauges of MODEL")
                                ->expected(2)->excludes(reference_option);
  app.add_option("--depth", depth, "still-water depth at the two gauges, m (with --reflection)")
      ->check(CLI::PositiveNumber)->needs(reflection_option);
  app.add_option("--gravity", gravity, "gravity, m s-2 (with --reflection; default 9.81)")->check(CLI::PositiveNumber);
  app.add_option("--f-min", f_min, "lowest frequency of the separation, Hz (with --reflection)")->check(CLI::NonNegativeNumber);
  app.add_option("--f-max", f_max, "highest frequency of the separation, Hz (with --reflection)")->check(CLI::PositiveNumber);

  return hycoast::run_app(app, argc, argv, [&]() {
    const auto start = std::chrono::steady_clock::now();
    Window window;
    if (window_values.size() == 2) {
      if (!(window_values[1] > window_values[0])) {
        throw hycoast::InputError(hycoast::input_message("command line", "--window", "expected T1 > T0"));
      }
      window = {window_values[0], window_values[1]};
    }
    const auto model = hycoast::waves::read_netcdf_series(model_path, variable);
    if (!reflection_gauges.empty()) {
      if (!(depth > 0.0)) {
        throw hycoast::InputError(hycoast::input_message("command line", "--depth", "expected the still-water depth (m) with --reflection"));
      }
      const StationSeries* pair[2] = {nullptr, nullptr};
      for (int i = 0; i < 2; ++i) {
        for (const auto& m : model) {
          if (m.name == reflection_gauges[i]) pair[i] = &m;
        }
        if (!pair[i]) {
          throw hycoast::InputError(hycoast::input_message(model_path, "station_name", "expected a gauge named " + reflection_gauges[i]));
        }
        if (!std::isfinite(pair[i]->x)) {
          throw hycoast::InputError(hycoast::input_message(model_path, "x", "expected the x of gauge " + reflection_gauges[i]));
        }
      }
      if (pair[0]->x > pair[1]->x) std::swap(pair[0], pair[1]);
      hycoast::waves::ReflectionAnalysis r;
      try {
        r = hycoast::waves::separate_incident_reflected(pair[0]->series, pair[0]->x, pair[1]->series, pair[1]->x,
                                                         depth, gravity, window, f_min, f_max);
      } catch (const std::invalid_argument& e) {
        throw hycoast::InputError(hycoast::input_message(model_path, "--reflection", e.what()));
      }
      std::cout << "{\n  \"model\": " << json_string(model_path) << ",\n  \"mode\": \"reflection\",\n  \"gauges\": ["
                << json_string(pair[0]->name) << ", " << json_string(pair[1]->name) << "],\n  \"x\": ["
                << json_number(pair[0]->x) << ", " << json_number(pair[1]->x) << "],\n  \"depth\": " << json_number(depth)
                << ",\n  \"window\": [" << json_number(window.begin) << ", " << json_number(window.end)
                << "],\n  \"incident_amplitude\": " << json_number(r.incident_amplitude)
                << ",\n  \"reflected_amplitude\": " << json_number(r.reflected_amplitude)
                << ",\n  \"incident_hm0\": " << json_number(r.incident_hm0)
                << ",\n  \"reflected_hm0\": " << json_number(r.reflected_hm0)
                << ",\n  \"reflection_coefficient\": " << json_number(r.reflection_coefficient)
                << ",\n  \"valid_band_hz\": [" << json_number(r.valid_f_min) << ", " << json_number(r.valid_f_max)
                << "],\n  \"energy_fraction_used\": " << json_number(r.energy_fraction_used) << "\n}\n";
      std::cerr << "wave_analysis: reflection at " << pair[0]->name << ", " << pair[1]->name << ": Kr "
                << json_number(r.reflection_coefficient) << " ("
                << json_number(100.0 * r.energy_fraction_used) << "% of the energy in the valid band)\n";
      return 0;
    }
    std::vector<StationSeries> reference;
    if (!text_gauges.empty()) {
      for (const auto& spec : text_gauges) {
        const auto equals = spec.find('=');
        if (equals == std::string::npos || equals == 0) {
          throw hycoast::InputError(hycoast::input_message("command line", "--text-gauge " + spec, "expected NAME[@X]=FILE"));
        }
        StationSeries gauge;
        gauge.name = spec.substr(0, equals);
        gauge.x = std::nan("");
        if (const auto at = gauge.name.find('@'); at != std::string::npos) {
          try {
            gauge.x = std::stod(gauge.name.substr(at + 1));
          } catch (const std::exception&) {
            throw hycoast::InputError(hycoast::input_message("command line", "--text-gauge " + spec, "expected NAME@X=FILE with X a number in metres"));
          }
          gauge.name = gauge.name.substr(0, at);
        }
        std::size_t duplicates = 0;
        gauge.series = hycoast::waves::read_text_series(spec.substr(equals + 1), variable, text_scale, &duplicates);
        if (duplicates) {
          std::cerr << "wave_analysis: note: " << spec.substr(equals + 1) << ": " << duplicates
                    << " rows repeating earlier rows exactly were ignored\n";
        }
        if (gauge.series.time.size() < 2) {
          throw hycoast::InputError(hycoast::input_message(spec.substr(equals + 1), "", "expected at least two samples"));
        }
        reference.push_back(std::move(gauge));
      }
      reference_path = "text gauges";
    } else if (!reference_path.empty()) {
      reference = hycoast::waves::read_netcdf_series(reference_path,
                                                     reference_variable.empty() ? variable : reference_variable);
    } else {
      throw hycoast::InputError(hycoast::input_message("command line", "reference", "expected a reference gauge file or --text-gauge"));
    }

    std::vector<Pair> pairs;
    std::vector<std::string> unmatched;
    for (const auto& r : reference) {
      if (!selected.empty() && std::find(selected.begin(), selected.end(), r.name) == selected.end()) continue;
      const StationSeries* partner = nullptr;
      for (const auto& m : model) {
        if (m.name == r.name) partner = &m;
      }
      for (const auto& m : model) {
        if (!partner && std::isfinite(m.x) && std::isfinite(r.x) && std::abs(m.x - r.x) <= x_tolerance) partner = &m;
      }
      if (partner) {
        pairs.push_back({partner, &r});
      } else {
        unmatched.push_back(r.name);
      }
    }
    for (const auto& name : selected) {
      bool found = false;
      for (const auto& p : pairs) found = found || p.reference->name == name;
      if (!found) {
        throw hycoast::InputError(hycoast::input_message(reference_path, "--gauge " + name,
                                                         "expected a gauge present in both files"));
      }
    }
    if (pairs.empty()) {
      throw hycoast::InputError(hycoast::input_message(
          model_path, "station", "expected at least one gauge matching " + reference_path + " by name or x"));
    }

    bool fitted = false;
    if (fit_shift > 0.0) {
      std::vector<TimeSeries> m, r;
      for (const auto& p : pairs) m.push_back(p.model->series), r.push_back(p.reference->series);
      double resolution = shift_resolution;
      if (resolution <= 0.0) {
        const auto& t = pairs.front().reference->series.time;
        resolution = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
      }
      try {
        shift = hycoast::waves::best_common_shift(m, r, fit_shift, resolution, window);
      } catch (const std::invalid_argument& e) {
        throw hycoast::InputError(hycoast::input_message("command line", "--fit-shift", e.what()));
      }
      fitted = true;
    }

    std::ostringstream json;
    json << "{\n  \"model\": " << json_string(model_path) << ",\n  \"reference\": " << json_string(reference_path)
         << ",\n  \"variable\": " << json_string(variable) << ",\n  \"window\": ["
         << json_number(window.begin) << ", " << json_number(window.end) << "],\n  \"shift\": "
         << json_number(shift) << ",\n  \"shift_fitted\": " << (fitted ? "true" : "false") << ",\n  \"gauges\": [";
    double armae_sum = 0.0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const auto& p = pairs[i];
      const TimeSeries model_on_reference_clock = shifted(p.model->series, shift);
      const auto& ref = p.reference->series;
      double score = 0.0;
      try {
        score = hycoast::waves::armae(p.model->series, ref, window, shift);
      } catch (const std::invalid_argument& e) {
        throw hycoast::InputError(hycoast::input_message(model_path, p.model->name, e.what()));
      }
      armae_sum += score;
      // Statistics over the common span, both on the reference's clock.
      Window common{std::max(window.begin, std::max(ref.time.front(), model_on_reference_clock.time.front())),
                    std::min(window.end, std::min(ref.time.back(), model_on_reference_clock.time.back()))};
      // Noise band: by default 2% of the reference's range in the window, so
      // that particle noise near the mean level (SPH gauges) adds no waves.
      double band = noise_band;
      if (band < 0.0) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (std::size_t j = 0; j < ref.time.size(); ++j) {
          if (ref.time[j] >= common.begin && ref.time[j] <= common.end) {
            lo = std::min(lo, ref.value[j]);
            hi = std::max(hi, ref.value[j]);
          }
        }
        band = hi > lo ? 0.02 * (hi - lo) : 0.0;
      }
      const auto sm = hycoast::waves::zero_crossing_statistics(model_on_reference_clock, common, band);
      const auto sr = hycoast::waves::zero_crossing_statistics(ref, common, band);
      const double gauge_period = period > 0.0 ? period : sr.mean_period;
      double lag = std::nan("");
      if (gauge_period > 0.0) {
        try {
          lag = hycoast::waves::phase_lag(ref, model_on_reference_clock, gauge_period, common);
        } catch (const std::invalid_argument&) {
          // shorter than one period: no phase lag to report (null)
        }
      }
      json << (i ? "," : "") << "\n    {\"name\": " << json_string(p.reference->name)
           << ", \"x\": " << json_number(p.reference->x) << ", \"armae\": " << json_number(score)
           << ", \"height_ratio\": " << json_number(sr.mean_height > 0 ? sm.mean_height / sr.mean_height : NAN)
           << ", \"significant_height_ratio\": "
           << json_number(sr.significant_height > 0 ? sm.significant_height / sr.significant_height : NAN)
           << ", \"model_mean_height\": " << json_number(sm.mean_height)
           << ", \"reference_mean_height\": " << json_number(sr.mean_height)
           << ", \"model_waves\": " << sm.wave_count << ", \"reference_waves\": " << sr.wave_count
           << ", \"period\": " << json_number(gauge_period) << ", \"phase_lag\": " << json_number(lag)
           << ", \"phase_lag_periods\": " << json_number(gauge_period > 0 ? lag / gauge_period : NAN)
           << ", \"noise_band\": " << json_number(band) << ", \"model_setup\": " << json_number(sm.mean_level)
           << ", \"reference_setup\": " << json_number(sr.mean_level) << "}";
    }
    const double mean_armae = armae_sum / static_cast<double>(pairs.size());
    json << "\n  ],\n  \"mean_armae\": " << json_number(mean_armae) << ",\n  \"unmatched\": [";
    for (std::size_t i = 0; i < unmatched.size(); ++i) json << (i ? ", " : "") << json_string(unmatched[i]);
    json << "]\n}\n";
    std::cout << json.str();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "wave_analysis: " << pairs.size() << " gauge pairs, mean ARMAE " << json_number(mean_armae)
              << ", shift " << json_number(shift) << " s" << (fitted ? " (fitted)" : "") << ", "
              << json_number(wall) << " s wall\n";
    return 0;
  });
}
