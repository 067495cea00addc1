// [zone.<name>]: what an internal face zone of the mesh is for the fluid (a zone without a table
// is an ordinary interior). porous_medium is the porous jump of src/fluid/porous_jump.hpp, valve
// the by-pass valve of src/fluid/valve.hpp; a filter (coupled cases,
// src/app/setup/coupled_setup.cpp) stops particles and may add that jump.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_zone(config::Schema& schema) {
  auto family = schema.family(
      "zone",
      "One table per internal face zone of the mesh that is more than an ordinary interior, "
      "named as the zone (a Gmsh physical group of internal faces).");
  family.type(
      "baffle",
      "A thin wall along the zone's faces: the mesh is cut there into two patches, "
      "<name>_a on the side its faces point from and <name>_b on the other, no-slip walls "
      "unless [boundary.<name>_a] / [boundary.<name>_b] say otherwise (e.g. for their forces, "
      "name them in a forces monitor).");
  auto porous = family.type(
      "porous_medium",
      "A thin porous medium on the zone's faces (a filter screen): the pressure jumps by "
      "dp = (mu t / K) u_n + C2 rho t |u_n| u_n / 2 across it (Darcy-Forchheimer); fluid.order = "
      "1 only.");
  porous.real("permeability", "m^2").positive().required().doc("Permeability K of the medium.");
  porous.real("thickness", "m").positive().required().doc("Thickness t of the medium.");
  porous.real("inertial_resistance", "1/m")
      .non_negative()
      .default_value(0.0)
      .doc("Forchheimer coefficient C2 (0: Darcy only).");

  auto filter = family.type(
      "filter",
      "Coupled cases: a filter, screen or strainer on the zone's faces. It stops particles "
      "(all of them, or those larger than a cut size) and is transparent to the fluid or adds "
      "the clean medium's Darcy-Forchheimer jump, as a porous_medium zone.");
  filter.enumeration("particles", {"ideal", "sieve"})
      .default_value("ideal")
      .doc("ideal: stops every particle; sieve: stops particles of diameter >= cut_diameter.");
  filter.real("cut_diameter", "m")
      .positive()
      .optional()
      .doc("Sieve: the smallest diameter stopped (the mesh opening).");
  filter.enumeration("fluid", {"transparent", "porous_jump"})
      .default_value("transparent")
      .doc(
          "transparent (the paper's ideal filter) or porous_jump: the clean medium's resistance "
          "(permeability, thickness, inertial_resistance; fluid.order = 1 only).");
  filter.real("permeability", "m^2").positive().optional().doc("porous_jump: permeability K.");
  filter.real("thickness", "m").positive().optional().doc("porous_jump: thickness t.");
  filter.real("inertial_resistance", "1/m")
      .non_negative()
      .optional()
      .doc("porous_jump: Forchheimer coefficient C2 (default 0).");
  auto valve = family.type(
      "valve",
      "A by-pass (relief) valve on the zone's faces (src/fluid/valve.hpp): shut, a Darcy "
      "resistance that leaks 1e-7 of the open flow at the cracking pressure; open, dp = zeta rho "
      "u_n^2 / 2 (plus a Darcy part of 1e-3 of the cracking pressure at the speed where zeta rho "
      "u^2 / 2 reaches it). It opens after the step at whose end the driving pressure difference "
      "(the area-weighted mean of p upstream - p downstream over the sensing zone's faces) is >= "
      "cracking_pressure, and re-seats after the one where it is < reseat_pressure. Transient "
      "runs, fluid.order = 1 only.");
  valve.real("cracking_pressure", "Pa")
      .positive()
      .required()
      .doc("Pressure difference that opens it.");
  valve.real("reseat_pressure", "Pa")
      .non_negative()
      .optional()
      .doc(
          "Pressure difference below which it re-seats, <= cracking_pressure (default: "
          "cracking_pressure).");
  valve.real("loss_coefficient", "-").positive().required().doc("Loss coefficient zeta when open.");
  valve.enumeration("characteristic", {"orifice", "relief"})
      .default_value("orifice")
      .doc(
          "The open valve's law: orifice, dp = zeta rho u^2 / 2 (a hole that opens); relief, the "
          "same plus a spring preload at reseat_pressure, so that an open valve holds about "
          "reseat_pressure while fuel flows and does not chatter when its orifice loss at the "
          "by-pass flow is below it.");
  valve.string("upstream_patch")
      .non_empty()
      .required()
      .doc(
          "A patch on the side the flow comes from (the inlet): it orients the valve's and the "
          "pressure zone's faces.");
  valve.string("pressure_zone")
      .non_empty()
      .optional()
      .doc(
          "The zone (e.g. the porous_medium filter) whose pressure difference drives the valve "
          "(default: the valve's own).");
  valve.string_array("pressure_patches")
      .optional()
      .doc(
          "Two patches [upstream, downstream] whose mean pressures' difference drives the valve "
          "instead of a zone's (the housing before and after a filter whose deposit's pressure "
          "drop lies upstream of its faces); not with pressure_zone.");
}

}  // namespace frazil::app::schema
