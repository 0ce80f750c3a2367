// Readers of the flat sections: physics, time, initial, output, solver, guards.
#include <algorithm>

#include "reader_detail.hpp"

namespace mpsflow::io_detail
{

void read_physics(const MapReader& top, PhysicsConfig& out)
{
    const MapReader m = top.map("physics");
    out.density = m.real("density");
    out.viscosity = m.real("viscosity");
    out.gravity = m.vec2("gravity");
}

namespace
{
/// An error about `key` of map `m`, cited at the line of `at` (a key that is present).
[[noreturn]] void fail_at(const MapReader& m, const std::string& key, const std::string& at,
                          const std::string& message)
{
    Value v = m.value(at);
    v.path = m.child_path(key);
    fail(m.source(), v, message);
}
} // namespace

void read_time(const MapReader& top, TimeConfig& out)
{
    const MapReader t = top.map("time");
    out.end = t.real("end");
    const bool has_dt = t.has("dt"), has_courant = t.has("courant"), has_max = t.has("dt_max");
    if (has_dt && has_courant)
        t.fail("courant", "give either time.dt (fixed step) or time.courant with time.dt_max, "
                          "not both");
    if (!has_dt && !has_courant)
        t.fail("dt", "missing: give time.dt (fixed step) or time.courant with time.dt_max");
    out.dt_min = t.real("dt_min");
    out.viscous_number = t.real("viscous_number");
    if (has_dt) {
        if (has_max)
            t.fail("dt_max", "applies only with time.courant (time.dt is a fixed step)");
        out.dt = t.real("dt");
        out.courant = 0;
        out.dt_max = 0;
        if (out.dt_min > out.dt)
            t.fail(t.has("dt_min") ? "dt_min" : "dt", "time.dt_min must not exceed time.dt");
        return;
    }
    if (!has_max)
        fail_at(t, "dt_max", "courant", "missing: time.courant requires time.dt_max");
    out.dt = 0;
    out.courant = t.real("courant");
    out.dt_max = t.real("dt_max");
    if (out.dt_min > out.dt_max)
        t.fail(t.has("dt_min") ? "dt_min" : "dt_max", "time.dt_min must not exceed time.dt_max");
}

void read_initial(const MapReader& top, InitialConfig& out)
{
    const MapReader m = top.map("initial");
    out.pressure = m.choice("pressure") == "hydrostatic" ? InitialConfig::Pressure::hydrostatic
                                                         : InitialConfig::Pressure::zero;
    out.jitter = m.real("jitter");
    out.seed = m.integer("seed");
}

void read_output(const MapReader& top, const std::string& name, OutputConfig& out)
{
    const MapReader m = top.map("output");
    out.interval = m.real("interval");
    const std::vector<std::string> fields = m.choice_list("fields");
    if (std::find(fields.begin(), fields.end(), "position") == fields.end())
        m.fail("fields", "must include 'position' (frames need the particle positions)");
    // Store in the declared order, so writers see one canonical order.
    out.fields.clear();
    for (const std::string& c : m.decl("fields").choices)
        if (std::find(fields.begin(), fields.end(), c) != fields.end())
            out.fields.push_back(c);
    out.dir_is_default = !m.has("dir");
    out.dir = out.dir_is_default ? "runs/" + name : m.text("dir");
    if (out.dir.empty())
        m.fail("dir", "must not be empty (omit it for runs/<name>)");
    out.checkpoint_interval = m.real("checkpoint_interval");
    out.checkpoint_wall_interval = m.real("checkpoint_wall_interval");
    out.progress_interval = m.real("progress_interval");
}

void read_solver(const MapReader& top, SolverConfig& out)
{
    const MapReader m = top.map("solver");
    out.ksp_type = m.text("ksp_type");
    if (out.ksp_type.empty())
        m.fail("ksp_type", "must not be empty");
    out.pc_type = m.text("pc_type");
    if (out.pc_type.empty())
        m.fail("pc_type", "must not be empty");
    out.rtol = m.real("rtol");
    out.atol = m.real("atol");
    out.max_it = static_cast<int>(m.integer("max_it")); // the declared range fits an int
    out.options_file = m.has("options_file") ? m.text("options_file") : std::string();
    out.keep_dry_wall_rows = m.choice("dry_wall_rows") == "keep";
    out.pc_radius = m.real("pc_radius");
}

void read_guards(const MapReader& top, GuardsConfig& out)
{
    const MapReader m = top.map("guards");
    out.leak = m.choice("leak") == "stop" ? GuardsConfig::Leak::stop : GuardsConfig::Leak::warn;
    out.min_distance = m.real("min_distance");
    out.max_courant = m.real("max_courant");
    out.max_retries = static_cast<int>(m.integer("max_retries"));
    out.max_particles = static_cast<long>(m.integer("max_particles"));
}

} // namespace mpsflow::io_detail
