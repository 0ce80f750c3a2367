// The table of declared case-file keys. The reader takes defaults and ranges from here, so
// this is the one place a key's contract is written (docs/case-format.md reproduces it).
#include <limits>
#include <utility>

#include "mpsflow/io/schema.hpp"
#include "mpsflow/mps/scheme.hpp"

namespace mpsflow
{

namespace
{

constexpr Real kInf = std::numeric_limits<Real>::infinity();

KeyRange gt(Real lo)
{
    return KeyRange{lo, kInf, true, false};
}
KeyRange ge(Real lo)
{
    return KeyRange{lo, kInf, false, false};
}
KeyRange closed(Real lo, Real hi)
{
    return KeyRange{lo, hi, false, false};
}
KeyRange left_open(Real lo, Real hi)
{
    return KeyRange{lo, hi, true, false};
}
KeyRange right_open(Real lo, Real hi)
{
    return KeyRange{lo, hi, false, true};
}
KeyRange open(Real lo, Real hi)
{
    return KeyRange{lo, hi, true, true};
}

/// Builder for one declaration: D(path, type, default, unit, doc).in(range).one_of(...)...
/// A default of "required" marks the key required.
struct D {
    KeyDecl k;
    D(std::string path, KeyType type, std::string def, std::string unit, std::string doc)
    {
        k.path = std::move(path);
        k.type = type;
        if (def == "required")
            k.required = true;
        else
            k.default_value = std::move(def);
        k.unit = std::move(unit);
        k.doc = std::move(doc);
    }
    D& in(KeyRange r) { return k.range = r, *this; }
    D& one_of(std::vector<std::string> c) { return k.choices = std::move(c), *this; }
    D& at_least(std::size_t n) { return k.min_items = n, *this; }
    D& only(std::vector<std::string> types) { return k.for_types = std::move(types), *this; }
    D& note(std::string text) { return k.default_note = std::move(text), *this; }
};

template <class E> std::vector<std::string> names(std::initializer_list<E> values)
{
    std::vector<std::string> out;
    for (E v : values)
        out.emplace_back(to_string(v));
    return out;
}

std::vector<std::string> preset_names()
{
    std::vector<std::string> out;
    for (const char* const* p = scheme_preset_names(); *p; ++p)
        out.emplace_back(*p);
    return out;
}

using T = KeyType;

void declare_top(std::vector<D>& v)
{
    v.push_back(D("name", T::string, "required", "",
                  "case name: letters, digits, '.', '_', '-'; default output dir runs/<name>/"));
    v.push_back(D("spacing", T::real, "required", "m", "initial particle spacing l0").in(gt(0)));
    v.push_back(D("physics", T::map, "", "", "fluid properties and body force"));
    v.push_back(D("physics.density", T::real, "1000", "kg/m^3", "fluid density rho").in(gt(0)));
    v.push_back(D("physics.viscosity", T::real, "0", "m^2/s",
                  "kinematic viscosity nu; 0 skips the viscous stage")
                    .in(ge(0)));
    v.push_back(D("physics.gravity", T::vec2, "[0, -9.81]", "m/s^2", "gravity vector g"));
}

void declare_scheme(std::vector<D>& v)
{
    using SS = SourceScheme;
    v.push_back(D("scheme", T::scheme, "original", "",
                  "a preset name, or a map with `preset` and component overrides"));
    v.push_back(D("scheme.preset", T::choice, "original", "", "the preset the overrides modify")
                    .one_of(preset_names()));
    auto comp = [&](const char* key, T type, const char* unit, const char* doc) -> D& {
        v.push_back(D(std::string("scheme.") + key, type, "", unit, doc).note("from preset"));
        return v.back();
    };
    comp("kernel", T::choice, "", "weight function w(r)")
        .one_of(names({KernelType::standard, KernelType::wendland}));
    comp("r_e", T::real, "l0", "effective radius for PND and gradient").in(left_open(1, 10));
    comp("r_e_lap", T::real, "l0", "effective radius for the Laplacian").in(left_open(1, 10));
    comp("wall", T::choice, "", "wall treatment")
        .one_of(names({WallTreatment::dummy_rows, WallTreatment::single_layer}));
    comp("dummy_rows", T::integer, "", "dummy rows behind walls (dummy-rows); 0 = ceil(r_e_lap)")
        .in(closed(0, 10));
    comp("surface", T::choice, "", "free-surface criterion")
        .one_of(names({SurfaceCriterion::pnd, SurfaceCriterion::two_pnd,
                       SurfaceCriterion::divergence, SurfaceCriterion::two_pnd_both}));
    comp("missing_wall", T::choice, "",
         "single-layer: add the absent dummy rows' PND (none | surface test only | all uses)")
        .one_of(names({MissingWall::none, MissingWall::surface, MissingWall::all}));
    comp("beta1", T::real, "", "surface if n* < beta1 n0 (PND on r_e)").in(left_open(0, 1));
    comp("beta2", T::real, "", "two-pnd: surface if n*_lap < beta2 n0_lap").in(left_open(0, 1));
    comp("beta_wall", T::real, "", "single-layer wall threshold, as a factor of beta1")
        .in(left_open(0, 1));
    comp("divergence_threshold", T::real, "", "divergence: surface if div r below this")
        .in(left_open(0, kDim));
    comp("source", T::choice, "", "PPE source term")
        .one_of(names({SS::pnd, SS::pnd_difference, SS::hs, SS::quasi_compressible,
                       SS::tanaka_masunaga, SS::kondo_koshizuka, SS::eos}));
    comp("relaxation", T::real, "", "relaxation alpha on the PND source").in(left_open(0, 1));
    comp("gamma", T::real, "",
         "density-invariance gamma (pnd-difference, tanaka-masunaga, kondo-koshizuka)")
        .in(closed(0, 1));
    comp("gamma_limit", T::real, "",
         "pnd-difference: largest |n^t - n0| / n0 the gamma term corrects; 0 = no limit")
        .in(ge(0));
    comp("gamma_walls", T::boolean, "",
         "pnd-difference: apply the gamma term to wall particles too");
    comp("gamma_surface", T::boolean, "",
         "pnd-difference: apply the gamma term to fluid particles within r_e of the free "
         "surface too");
    comp("gradient", T::choice, "", "pressure gradient form")
        .one_of(names({GradientScheme::original, GradientScheme::conservative}));
    comp("gradient_correction", T::choice, "",
         "multiply the pressure gradient by the inverse moment matrix (corrective matrix): "
         "nowhere, next to walls, or on every non-surface fluid particle")
        .one_of(names({GradientCorrectionScope::none, GradientCorrectionScope::walls,
                       GradientCorrectionScope::all}));
    comp("gradient_correction_floor", T::real, "",
         "gradient_correction: smallest eigenvalue of the moment matrix that is corrected "
         "(a full neighbourhood gives about 1)")
        .in(left_open(0, 1));
    comp("surface_depth", T::real, "l0",
         "Dirichlet pressure of free-surface particles: rho g.m at this depth below a still "
         "surface (m: towards the neighbours), PPE sources only; 0 = P = 0")
        .in(closed(0, 1));
    comp("xsph_eps", T::real, "", "XSPH-like velocity smoothing epsilon; 0 = off").in(closed(0, 1));
    comp("xsph_speed", T::real, "m/s",
         "XSPH on slow fluid only: pairs weighted by max(0, 1 - |u| / xsph_speed); 0 = all")
        .in(ge(0));
    comp("compressibility", T::real, "1/Pa", "artificial compressibility; 0 = off").in(ge(0));
    comp("collision", T::real, "", "collision coefficient; 0 = off").in(closed(0, 1));
    comp("collision_distance", T::real, "l0", "distance below which particles collide")
        .in(left_open(0, 1));
    comp("pressure_blend", T::real, "",
         "PPE solvers: keep blend P_solved + (1 - blend) P_previous on PPE rows; 1 = off")
        .in(left_open(0, 1));
    comp("negative_pressure", T::choice, "", "what to do with negative pressures")
        .one_of(names({NegativePressure::keep, NegativePressure::clamp}));
    comp("clamp_floor", T::real, "Pa",
         "negative_pressure clamp: pressures below this are raised to it; 0 = clamp at 0")
        .in(closed(-1e9, 0));
    comp("sound_speed", T::real, "m/s",
         "sound speed of eos and of eq. 13's term (quasi-compressible); 0 = derived")
        .in(ge(0));
    comp("acoustic_courant", T::real, "",
         "eos, eq. 13's term: the step obeys sound_speed dt / l0 <= this")
        .in(left_open(0, 1));
    comp("quasi_compressibility", T::boolean, "",
         "hs, tanaka-masunaga: add eq. 13's (P^{k+1} - P^k) / (c^2 dt^2)");
    comp("kk_beta", T::real, "", "kondo-koshizuka beta (with gamma <= beta)").in(closed(0, 1));
}

void declare_time(std::vector<D>& v)
{
    v.push_back(D("time", T::map, "", "", "time span and step control"));
    v.push_back(D("time.end", T::real, "required", "s", "simulated end time").in(gt(0)));
    v.push_back(
        D("time.dt", T::real, "", "s", "fixed time step (give dt, or courant + dt_max)").in(gt(0)));
    v.push_back(D("time.courant", T::real, "", "",
                  "adaptive step: Courant number u_max dt / l0 (needs dt_max)")
                    .in(left_open(0, 1)));
    v.push_back(D("time.dt_max", T::real, "", "s", "largest adaptive step (with courant)")
                    .in(gt(0))
                    .note("required with courant"));
    v.push_back(
        D("time.dt_min", T::real, "1e-8", "s", "smallest step before the run stops").in(gt(0)));
    v.push_back(
        D("time.viscous_number", T::real, "0.25", "", "viscous limit nu dt / l0^2 when nu > 0")
            .in(left_open(0, 1)));
}

void declare_fluid_and_walls(std::vector<D>& v)
{
    v.push_back(D("geometry", T::map, "", "", "the scene: fluid regions, walls, inlets, outlets"));
    v.push_back(D("geometry.fluid", T::list, "required", "", "fluid regions").at_least(1));
    v.push_back(D("geometry.fluid[].type", T::choice, "required", "", "region shape")
                    .one_of({"box", "polygon"}));
    v.push_back(
        D("geometry.fluid[].min", T::vec2, "required", "m", "lower-left corner").only({"box"}));
    v.push_back(D("geometry.fluid[].max", T::vec2, "required", "m",
                  "upper-right corner (> min in both axes)")
                    .only({"box"}));
    v.push_back(D("geometry.fluid[].points", T::points, "required", "m",
                  "polygon vertices, implicitly closed")
                    .at_least(3)
                    .only({"polygon"}));
    v.push_back(D("geometry.fluid[].velocity", T::vec2, "[0, 0]", "m/s", "initial velocity"));
    v.push_back(
        D("geometry.walls", T::list, "required", "", "walls (one particle row each)").at_least(1));
    v.push_back(D("geometry.walls[].name", T::string, "", "",
                  "optional unique name: letters, digits, '_', '-'")
                    .note("none"));
    v.push_back(D("geometry.walls[].type", T::choice, "required", "", "wall shape")
                    .one_of({"polyline", "arc", "points", "generator"}));
    v.push_back(D("geometry.walls[].points", T::points, "required", "m",
                  "polyline vertices, or a sampled curve")
                    .at_least(2)
                    .only({"polyline", "points"}));
    v.push_back(
        D("geometry.walls[].closed", T::boolean, "false", "", "join the last point to the first")
            .only({"polyline", "points"}));
    v.push_back(D("geometry.walls[].center", T::vec2, "required", "m", "arc centre").only({"arc"}));
    v.push_back(D("geometry.walls[].radius", T::real, "required", "m", "arc radius")
                    .in(gt(0))
                    .only({"arc"}));
    v.push_back(D("geometry.walls[].start", T::real, "required", "deg",
                  "arc start angle, counter-clockwise from +x")
                    .only({"arc"}));
    v.push_back(D("geometry.walls[].end", T::real, "required", "deg",
                  "arc end angle; travel start -> end, |end - start| <= 360")
                    .only({"arc"}));
    v.push_back(D("geometry.walls[].generator", T::string, "required", "",
                  "curve generator name, e.g. wes_ogee")
                    .only({"generator"}));
    v.push_back(
        D("geometry.walls[].params", T::real_map, "{}", "SI", "generator parameters (name: number)")
            .only({"generator"}));
    v.push_back(D("geometry.walls[].offset", T::real, "0", "l0",
                  "the line is the wall surface; the particle row lies this far behind it")
                    .in(closed(0, 10))
                    .only({"polyline", "points", "arc"}));
    v.push_back(D("geometry.walls[].fluid_side", T::choice, "left", "",
                  "side of the fluid relative to the direction of travel")
                    .one_of({"left", "right"}));
}

void declare_inlets_outlets(std::vector<D>& v)
{
    v.push_back(D("geometry.inlets", T::list, "[]", "", "inflow segments"));
    v.push_back(D("geometry.inlets[].a", T::vec2, "required", "m", "segment start"));
    v.push_back(D("geometry.inlets[].b", T::vec2, "required", "m",
                  "segment end; fluid enters on the left of a -> b"));
    v.push_back(D("geometry.inlets[].velocity", T::real, "", "m/s",
                  "inflow speed normal to the segment (or discharge)")
                    .in(gt(0)));
    v.push_back(D("geometry.inlets[].discharge", T::real, "", "m^2/s",
                  "discharge per unit width (or velocity)")
                    .in(gt(0)));
    v.push_back(D("geometry.inlets[].rows", T::integer, "4", "",
                  "rows of inlet particles behind the segment")
                    .in(closed(1, 20)));
    v.push_back(D("geometry.outlets", T::list, "[]", "", "outflow segments or regions"));
    v.push_back(D("geometry.outlets[].type", T::choice, "required", "", "outlet shape")
                    .one_of({"segment", "box"}));
    v.push_back(D("geometry.outlets[].a", T::vec2, "required", "m",
                  "segment start; particles crossing to the right of a -> b are removed")
                    .only({"segment"}));
    v.push_back(
        D("geometry.outlets[].b", T::vec2, "required", "m", "segment end").only({"segment"}));
    v.push_back(D("geometry.outlets[].min", T::vec2, "required", "m",
                  "region lower-left corner; particles inside are removed")
                    .only({"box"}));
    v.push_back(D("geometry.outlets[].max", T::vec2, "required", "m", "region upper-right corner")
                    .only({"box"}));
}

void declare_initial_output(std::vector<D>& v)
{
    v.push_back(D("initial", T::map, "", "", "initial state"));
    v.push_back(D("initial.pressure", T::choice, "zero", "", "initial fluid pressure")
                    .one_of({"zero", "hydrostatic"}));
    v.push_back(D("initial.jitter", T::real, "0", "l0",
                  "random displacement of each fluid particle, uniform in [-a, a) per axis; 0 = off")
                    .in(closed(0, 0.4)));
    v.push_back(D("initial.seed", T::integer, "1", "", "seed of the jitter's random numbers")
                    .in(closed(0, 1e15)));
    v.push_back(D("output", T::map, "", "", "frames, checkpoints, progress"));
    v.push_back(D("output.interval", T::real, "0", "s",
                  "simulated time between frames; 0 = first and last only")
                    .in(ge(0)));
    v.push_back(D("output.fields", T::choice_list,
                  "[position, velocity, pressure, pnd, kind, "
                  "flags, id]",
                  "", "per-particle fields written to frames (must include position)")
                    .one_of({"position", "velocity", "pressure", "pnd", "kind", "flags", "id"})
                    .at_least(1)
                    .note("all"));
    v.push_back(D("output.dir", T::string, "", "", "output directory, as written (relative kept)")
                    .note("runs/<name>"));
    v.push_back(D("output.checkpoint_interval", T::real, "0", "s",
                  "simulated time between checkpoints; 0 = at the end only")
                    .in(ge(0)));
    v.push_back(D("output.checkpoint_wall_interval", T::real, "0", "s",
                  "wall-clock time between checkpoints; 0 = off")
                    .in(ge(0)));
    v.push_back(
        D("output.progress_interval", T::real, "2", "s", "wall-clock time between progress lines")
            .in(ge(0)));
}

void declare_probes(std::vector<D>& v)
{
    const std::string p = "probes.list[].";
    v.push_back(D("probes", T::probes, "[]", "", "a list of probes, or a map {every, list}"));
    v.push_back(
        D("probes.every", T::integer, "1", "steps", "sample every N steps").in(closed(1, 1e9)));
    v.push_back(D("probes.list", T::list, "[]", "", "the probes (`probes: [...]` is short)"));
    v.push_back(
        D(p + "name", T::string, "required", "", "unique column name: letters, digits, '_', '-'"));
    v.push_back(D(p + "type", T::choice, "required", "", "what the probe measures")
                    .one_of({"pressure", "front", "depth", "head", "discharge", "force"}));
    v.push_back(
        D(p + "point", T::vec2, "", "m", "pressure at one point (or points)").only({"pressure"}));
    v.push_back(D(p + "points", T::points, "", "m", "pressure at several points (or point)")
                    .at_least(1)
                    .only({"pressure"}));
    v.push_back(
        D(p + "origin", T::vec2, "required", "m", "inner wall point the front is measured from")
            .only({"front"}));
    v.push_back(D(p + "direction", T::vec2, "[1, 0]", "", "direction of travel (normalised)")
                    .only({"front"}));
    v.push_back(D(p + "x", T::reals, "required", "m", "station(s): a number or a list")
                    .at_least(1)
                    .only({"depth", "head"}));
    v.push_back(
        D(p + "bed", T::real, "0", "m", "bed level y that depth is measured from").only({"depth"}));
    v.push_back(D(p + "datum", T::real, "0", "m", "datum level y that head is measured from")
                    .only({"head"}));
    v.push_back(D(p + "a", T::vec2, "required", "m", "segment start").only({"discharge", "force"}));
    v.push_back(D(p + "b", T::vec2, "required", "m", "segment end").only({"discharge", "force"}));
    v.push_back(D(p + "window", T::real, "0", "s", "averaging window; 0 = per step")
                    .in(ge(0))
                    .only({"discharge"}));
}

void declare_solver_guards(std::vector<D>& v)
{
    v.push_back(D("solver", T::map, "", "", "PPE solver defaults (options -ppe_* override)"));
    v.push_back(D("solver.ksp_type", T::string, "cg", "", "PETSc KSP type"));
    v.push_back(D("solver.pc_type", T::string, "hypre", "", "PETSc PC type"));
    v.push_back(D("solver.rtol", T::real, "1e-8", "", "relative tolerance").in(open(0, 1)));
    v.push_back(D("solver.atol", T::real, "1e-50", "", "absolute tolerance").in(ge(0)));
    v.push_back(D("solver.max_it", T::integer, "1000", "", "iteration limit").in(closed(1, 1e9)));
    v.push_back(D("solver.options_file", T::string, "", "",
                  "PETSc options file, as written (relative kept)")
                    .note("none"));
    v.push_back(D("solver.dry_wall_rows", T::choice, "keep", "",
                  "dummy-rows walls, wall particles without fluid within r_e,lap: "
                  "skip = no PPE row, keep = the free-surface test's role")
                    .one_of({"skip", "keep"}));
    v.push_back(D("solver.pc_radius", T::real, "2.5", "l0",
                  "AMG built from the PPE matrix without pairs farther apart than this "
                  "(CG still solves the full matrix); 0, or scheme.r_e_lap or more = the full "
                  "matrix")
                    .in(ge(0)));
    v.push_back(D("guards", T::map, "", "", "run-time checks"));
    v.push_back(D("guards.leak", T::choice, "warn", "", "on fluid leaking through a wall")
                    .one_of({"warn", "stop"}));
    v.push_back(
        D("guards.min_distance", T::real, "0", "l0", "stop if two particles come closer; 0 = off")
            .in(right_open(0, 1)));
    v.push_back(
        D("guards.max_courant", T::real, "1", "", "stop above this Courant number").in(gt(0)));
    v.push_back(D("guards.max_retries", T::integer, "0", "",
                  "halve dt and retry a failed step this many times")
                    .in(closed(0, 30)));
    v.push_back(D("guards.max_particles", T::integer, "20000000", "",
                  "refuse cases estimated larger than this")
                    .in(closed(1, 1e15)));
}

void declare_parallel(std::vector<D>& v)
{
    v.push_back(D("parallel", T::map, "", "", "domain decomposition and load balance"));
    v.push_back(D("parallel.decomposition", T::choice, "metis", "",
                  "cell-grid partition: METIS graph or x slabs")
                    .one_of({"metis", "slab"}));
    v.push_back(D("parallel.rebalance_threshold", T::real, "0.1", "",
                  "re-partition when max/mean work exceeds 1 + this")
                    .in(left_open(0, 10)));
    v.push_back(D("parallel.rebalance_check", T::integer, "20", "steps",
                  "steps between imbalance checks")
                    .in(closed(1, 1e9)));
    v.push_back(D("parallel.ppe_row_weight", T::integer, "6", "",
                  "work of a PPE row beyond its particle's 1")
                    .in(closed(0, 1000)));
    v.push_back(D("parallel.reorder_interval", T::integer, "0", "steps",
                  "steps between sorts of each rank's particles along a Z-order curve; 0 = never")
                    .in(closed(0, 1e9)));
}

void declare_spillway(std::vector<D>& v)
{
    v.push_back(D("spillway", T::map, "", "",
                  "summary.json figures of a spillway: discharge, head, C = q / He^1.5"));
    v.push_back(D("spillway.head_probe", T::string, "required", "",
                  "a head probe whose datum is the crest level; h = mean over its stations"));
    v.push_back(D("spillway.discharge_probe", T::string, "required", "",
                  "a discharge probe; q = its time mean"));
    v.push_back(D("spillway.height", T::real, "", "m",
                  "P, the crest above the approach bed: V = q / (h + P)")
                    .in(gt(0))
                    .note("the wes_ogee wall's"));
    v.push_back(D("spillway.window", T::vec2, "", "s", "[t0, t1] of the time means, t0 < t1")
                    .in(ge(0))
                    .note("the last second"));
}

} // namespace

const std::vector<KeyDecl>& declared_keys()
{
    static const std::vector<KeyDecl> keys = [] {
        std::vector<D> v;
        declare_top(v);
        declare_scheme(v);
        declare_time(v);
        declare_fluid_and_walls(v);
        declare_inlets_outlets(v);
        declare_initial_output(v);
        declare_probes(v);
        declare_solver_guards(v);
        declare_parallel(v);
        declare_spillway(v);
        std::vector<KeyDecl> out;
        out.reserve(v.size());
        for (D& d : v)
            out.push_back(std::move(d.k));
        return out;
    }();
    return keys;
}

} // namespace mpsflow
