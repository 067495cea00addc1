// [fluid]: the carrier liquid (jet fuel) and its solver settings.
// Defaults are the paper's set-up (Marechal et al. 2014 §4, references.md §14);
// read into coupling::FilterCaseParams by src/app/runners/filter.cpp.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_fluid(config::Schema& schema) {
  auto s = schema.section("fluid", "Carrier liquid (jet fuel) and its solver settings.");
  s.real("inlet_velocity", "m/s")
      .positive()
      .default_value(0.1)
      .doc(
          "Coupled solver (the filter channel): uniform inlet velocity (with `inlet.kind = "
          "\"pump_curve\"`: the initial one).");
  s.real("density", "kg/m^3").positive().default_value(850.0).doc("Fuel density.");
  s.real("viscosity", "Pa s").positive().default_value(1e-3).doc("Fuel dynamic viscosity.");
  s.integer("max_outer_iterations")
      .positive()
      .default_value(20)
      .doc("Transient SIMPLE outer iterations per time step, at most.");
  s.real("outer_tolerance", "-")
      .positive()
      .default_value(1e-5)
      .doc("Outer iterations stop when every normalised residual is below this.");
  s.real("divergence_speed_factor", "-")
      .greater_than(1.0)
      .default_value(1e3)
      .doc(
          "The run stops as diverged when a cell's speed exceeds this factor times the largest "
          "speed the boundary conditions have set in the run (boundary velocities, and sqrt(2 dp "
          "/ rho) over the fixed pressures) or the initial field had; not checked when neither "
          "moves (walls at rest, fluid at rest).");
  s.real("relax_velocity", "-")
      .greater_than(0.0)
      .max(1.0)
      .default_value(0.8)
      .doc("Implicit under-relaxation of the momentum equation.");
  s.boolean("steady").default_value(false).doc(
      "solver = fluid: solve the steady equations (SIMPLE, up to max_steady_iterations) "
      "instead of stepping in time; [time] is then not used.");
  s.integer("max_steady_iterations")
      .positive()
      .default_value(5000)
      .doc("Steady SIMPLE iterations, at most (fluid.steady = true).");
  s.enumeration("algorithm", {"simple", "simplec", "piso"})
      .default_value("simple")
      .doc(
          "Pressure-velocity coupling: SIMPLE, SIMPLEC (consistent pressure-correction "
          "coefficient, Van Doormaal & Raithby 1984; steady or transient, usually with "
          "relax_pressure = 1, its default) or PISO (transient only; a steady solve then uses "
          "SIMPLE).");
  s.enumeration("time_scheme", {"bdf1", "bdf2"})
      .default_value("bdf1")
      .doc("Time discretisation: backward Euler (bdf1) or second-order backward (bdf2).");
  s.integer("order").min(1).max(3).default_value(1).doc(
      "Degree p of the MLS reconstruction of face values and gradients (scheme order p + 1): "
      "1 is the robust second-order baseline; 2 and 3 add deferred high-order corrections "
      "(docs/validation/fluid.md, MLS orders 2-3).");
  s.integer("non_orthogonal_correctors")
      .min(-1)
      .max(5)
      .default_value(-1)
      .doc(
          "Extra pressure-correction solves with the deferred non-orthogonal term (method.md "
          "§2.4); -1: automatic, 1 when the mesh's largest non-orthogonality exceeds 20 degrees "
          "(split triangles, tetrahedra), else 0; off with a filter medium.");
  s.enumeration("pressure_solver", {"cg_ic", "cg_amg"})
      .default_value("cg_ic")
      .doc(
          "Linear solver of the pressure correction: conjugate gradients with incomplete "
          "Cholesky (Eigen), or with hypre's algebraic multigrid through PETSc, whose iterations "
          "stay bounded as the mesh grows (docs/performance/linalg.md).");
  s.integer("pressure_preconditioner_reuse")
      .positive()
      .default_value(1)
      .doc(
          "cg_amg: pressure solves one multigrid hierarchy serves before it is rebuilt (1: "
          "rebuilt whenever the matrix changes; about 20 costs a few iterations and saves most "
          "of the set-up).");
  s.real("relax_pressure", "-")
      .min(0.0)
      .max(1.0)
      .default_value(0.0)
      .doc(
          "Under-relaxation of the pressure correction; 0 takes the algorithm's default "
          "(SIMPLE 0.3, SIMPLEC 1).");
}

}  // namespace frazil::app::schema
