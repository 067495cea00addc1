// [injection]: ice particles released at the inlet.
// Defaults are the paper's set-up (Marechal et al. 2014 §4, references.md §14);
// read into coupling::FilterCaseParams by src/app/runners/filter.cpp.
#include "app/schema/release_keys.hpp"

namespace frazil::app::schema {

void declare_release_keys(config::SectionBuilder& s) {
  s.real("ice_density", "kg/m^3").positive().default_value(917.0).doc("Density of ice.");
  s.real("porosity", "-")
      .min(0.0)
      .less_than(1.0)
      .default_value(0.5)
      .doc("Intra-particle porosity, filled with fuel (paper: 0.1-0.5).");
  s.real("r_min", "m")
      .positive()
      .default_value(150e-6)
      .doc("Smallest particle radius (log-normal radii: the law is truncated here).");
  s.real("r_max", "m")
      .positive()
      .default_value(250e-6)
      .doc("Largest particle radius (log-normal radii: the law is truncated here).");
  s.enumeration("radius_distribution", {"uniform", "log_normal"})
      .default_value("uniform")
      .doc(
          "Law of the radii: uniform in [r_min, r_max] (the paper), or log-normal of median "
          "log_normal_median and log-standard deviation log_normal_sigma, truncated to "
          "[r_min, r_max] (the law conditioned on the range, no atoms at the ends); "
          "at least 5 % of the law must lie in the range.");
  s.real("log_normal_median", "m")
      .positive()
      .default_value(200e-6)
      .doc("Median radius of the log-normal law (radius_distribution = \"log_normal\" only).");
  s.real("log_normal_sigma", "-")
      .positive()
      .max(3.0)
      .default_value(0.2)
      .doc(
          "Standard deviation of ln r (the geometric standard deviation is exp(sigma); "
          "radius_distribution = \"log_normal\" only).");
  s.real("stop_time", "s")
      .positive()
      .optional()
      .doc("No injection after this time; default: inject for the whole run.");
}

void declare_injection(config::Schema& schema) {
  auto s = schema.section("injection", "Ice particles released at the inlet.");
  s.real("concentration_ppm", "ppm")
      .positive()
      .max(1e5)
      .default_value(10000.0)
      .doc("Ice volume (1 - porosity) V_p per volume of fuel fed (the paper's 10 000 ppm).");
  declare_release_keys(s);
  s.integer("seed").non_negative().default_value(20140401).doc(
      "Seed of the random positions and radii: the same seed gives the same run, bit for bit.");
}

}  // namespace frazil::app::schema
