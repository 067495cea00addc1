#pragma once
// What `frazil report RESULTS_DIR` tells about a run (docs/outputs.md, "The clogging report"),
// gathered from the results folder alone: the case (its resolved case.toml), the pressure drop
// Δp(t) and flow rate Q(t) (series.csv columns, else the pressure_difference and flow_rate
// monitors), the by-pass valves (their monitors: the times of opening and re-seating, the flow
// split between filter and by-pass over time, the filter's share being the total flow Q(t),
// interpolated at the valve monitor's times, less the valve's), the ice that crossed the valve
// and filter zones (each passage monitor's last row, with its size classes), the deposit
// (series.csv's deposit columns, or each deposit monitor's last row, with its size classes) and
// the captured ice by size class (the last particles/*.vtp: the
// particles of state 1, each of mass ρ_ice (1 − ε_p) 4/3 π r³, the sphere it stands for, also in
// 2D). The page writers (report_pages.hpp) turn it into HTML and Markdown.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/report/resolved_case.hpp"

namespace frazil::app {

struct TimeSeries {
  std::string label;  // "pressure drop Δp"
  std::string unit;
  std::string source;  // "series.csv" or "monitors/dp.csv"
  std::vector<double> t, y;
};

struct ValveEvent {
  double time = 0.0;   // s: the end of the step after which it changed
  bool opened = true;  // false: re-seated
};

struct ValveReport {
  std::string name;
  std::optional<double> opened_at;  // s: the end of the first step after which it is open
  bool open_at_end = false;
  double valve_flow = 0.0;            // at the end
  std::optional<double> filter_flow;  // total − valve, when the total flow is known
  std::optional<double> total_flow;
  std::vector<ValveEvent> events;  // every opening and re-seating, in time order
  // Over time, at the valve monitor's rows: the flow through the valve and the total flow
  // (NaN where the run's flow rate does not reach; empty without a flow rate).
  std::vector<double> t, valve_q, total_q;
};

// A size class of a monitor's columns (render/monitor_figures.hpp, size_class_column).
struct MonitorClass {
  double r_lo = 0.0, r_hi = 0.0;  // m
  double count = 0.0;
  double mass = 0.0;  // kg (kg/m in 2D)
};

// A passage monitor's last row: the ice that crossed a filter or valve zone since the start.
struct PassageReport {
  std::string name;    // the monitor
  std::string zone;    // from the resolved case, "" if unknown
  bool valve = false;  // the zone is a valve (the by-pass)
  double passed = 0, returned = 0, passed_mass = 0, returned_mass = 0;
  std::vector<MonitorClass> classes;
};

struct SizeClass {
  double r_lo = 0.0, r_hi = 0.0;  // m, [r_lo, r_hi) (the last class includes r_hi)
  long count = 0;
  double mass = 0.0;  // kg
};

struct DepositReport {
  std::string source;               // "series.csv" or "monitor cake"
  std::optional<double> thickness;  // m (mean over the zone for a monitor)
  std::optional<double> thickness_max;
  std::optional<double> fuel_fraction;
  std::optional<double> captured;
  std::optional<double> captured_mass;  // the monitor's, kg (kg/m in 2D)
  std::vector<MonitorClass> classes;    // a deposit monitor's size classes
};

struct CapturedIce {
  double time = 0.0;  // of the particles file
  std::string file;
  long captured = 0;
  long particles = 0;
  double mass = 0.0;  // kg, the sum over the classes
  double ice_density = 917.0, porosity = 0.5;
  std::vector<SizeClass> classes;
};

struct CloggingReport {
  std::filesystem::path results;
  ResolvedCase kase;
  std::string name, solver, description;
  int dim = 3;
  std::optional<TimeSeries> pressure_drop, flow_rate;
  std::vector<ValveReport> valves;  // empty: no valve
  std::vector<PassageReport> passages;
  std::vector<DepositReport> deposits;
  std::optional<CapturedIce> ice;  // nullopt: no particles file
  double end_time = 0.0;
};

// The size classes of the captured particles: `n` classes of equal width over [r_lo, r_hi], each
// particle of state 1 counted in its class with mass ρ (1 − ε) 4/3 π r³. Radii outside the
// range go to the first or last class.
std::vector<SizeClass> size_classes(const std::vector<double>& radius,
                                    const std::vector<double>& state, double r_lo, double r_hi,
                                    int n, double ice_density, double porosity);

// Reads the results folder. InputError if it does not exist or has neither series.csv nor
// monitors.
CloggingReport gather_clogging_report(const std::filesystem::path& results);

}  // namespace frazil::app
