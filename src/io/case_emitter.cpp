// emit_case_yaml: the resolved case, every key written, in the case-file format.
#include <yaml-cpp/yaml.h>

#include "mpsflow/io/case_reader.hpp"
#include "reader_detail.hpp"

namespace mpsflow
{

namespace
{

using io_detail::format_real;

/// Thin key/value writer over YAML::Emitter; vectors and short lists in flow style.
class Writer
{
  public:
    YAML::Emitter out;

    void real(const char* key, Real v) { out << YAML::Key << key << YAML::Value << format_real(v); }
    void integer(const char* key, long long v) { out << YAML::Key << key << YAML::Value << v; }
    void text(const char* key, const std::string& v)
    {
        out << YAML::Key << key << YAML::Value << v;
    }
    void boolean(const char* key, bool v)
    {
        out << YAML::Key << key << YAML::Value << (v ? "true" : "false");
    }
    void vec(const char* key, const Vec2& v)
    {
        out << YAML::Key << key << YAML::Value;
        flow_vec(v);
    }
    void points(const char* key, const std::vector<Vec2>& pts)
    {
        out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const Vec2& p : pts)
            flow_vec(p);
        out << YAML::EndSeq;
    }
    void reals(const char* key, const std::vector<Real>& xs)
    {
        out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (Real x : xs)
            out << format_real(x);
        out << YAML::EndSeq;
    }
    void texts(const char* key, const std::vector<std::string>& xs)
    {
        out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq;
        for (const std::string& x : xs)
            out << x;
        out << YAML::EndSeq;
    }
    void begin_map(const char* key) { out << YAML::Key << key << YAML::Value << YAML::BeginMap; }
    void end_map() { out << YAML::EndMap; }
    /// A block list of maps; an empty list is written `[]`.
    void begin_list(const char* key, bool empty)
    {
        out << YAML::Key << key << YAML::Value;
        if (empty)
            out << YAML::Flow;
        out << YAML::BeginSeq;
    }
    void end_list() { out << YAML::EndSeq; }

  private:
    void flow_vec(const Vec2& v)
    {
        out << YAML::Flow << YAML::BeginSeq << format_real(v[0]) << format_real(v[1])
            << YAML::EndSeq;
    }
};

void write_scheme(Writer& w, const SchemeConfig& s)
{
    w.begin_map("scheme");
    w.text("preset", s.preset);
    w.text("kernel", to_string(s.kernel));
    w.real("r_e", s.r_e);
    w.real("r_e_lap", s.r_e_lap);
    w.text("wall", to_string(s.wall));
    w.integer("dummy_rows", s.dummy_rows);
    w.text("surface", to_string(s.surface));
    w.text("missing_wall", to_string(s.missing_wall));
    w.real("beta1", s.beta1);
    w.real("beta2", s.beta2);
    w.real("beta_wall", s.beta_wall);
    w.real("divergence_threshold", s.divergence_threshold);
    w.text("source", to_string(s.source));
    w.real("relaxation", s.relaxation);
    w.real("gamma", s.gamma);
    w.real("gamma_limit", s.gamma_limit);
    w.boolean("gamma_walls", s.gamma_walls);
    w.boolean("gamma_surface", s.gamma_surface);
    w.text("gradient", to_string(s.gradient));
    w.text("gradient_correction", to_string(s.gradient_correction));
    w.real("gradient_correction_floor", s.gradient_correction_floor);
    w.real("surface_depth", s.surface_depth);
    w.real("xsph_eps", s.xsph_eps);
    w.real("xsph_speed", s.xsph_speed);
    w.real("compressibility", s.compressibility);
    w.real("collision", s.collision);
    w.real("collision_distance", s.collision_distance);
    w.real("pressure_blend", s.pressure_blend);
    w.text("negative_pressure", to_string(s.negative_pressure));
    w.real("clamp_floor", s.clamp_floor);
    w.real("sound_speed", s.sound_speed);
    w.real("acoustic_courant", s.acoustic_courant);
    w.boolean("quasi_compressibility", s.quasi_compressibility);
    w.real("kk_beta", s.kk_beta);
    w.end_map();
}

void write_time(Writer& w, const TimeConfig& t)
{
    w.begin_map("time");
    w.real("end", t.end);
    if (t.dt > 0) {
        w.real("dt", t.dt);
    } else {
        w.real("courant", t.courant);
        w.real("dt_max", t.dt_max);
    }
    w.real("dt_min", t.dt_min);
    w.real("viscous_number", t.viscous_number);
    w.end_map();
}

void write_wall(Writer& w, const WallSpec& s)
{
    static const char* const types[] = {"polyline", "arc", "points", "generator"};
    w.out << YAML::BeginMap;
    if (!s.name.empty())
        w.text("name", s.name);
    w.text("type", types[static_cast<int>(s.type)]);
    switch (s.type) {
    case WallSpec::Type::polyline:
    case WallSpec::Type::points:
        w.points("points", s.points);
        w.boolean("closed", s.closed);
        break;
    case WallSpec::Type::arc:
        w.vec("center", s.center);
        w.real("radius", s.radius);
        w.real("start", s.angle_start);
        w.real("end", s.angle_end);
        break;
    case WallSpec::Type::generator:
        w.text("generator", s.generator);
        w.out << YAML::Key << "params" << YAML::Value << YAML::Flow << YAML::BeginMap;
        for (const auto& [k, v] : s.params)
            w.real(k.c_str(), v);
        w.out << YAML::EndMap;
        break;
    }
    w.text("fluid_side", s.fluid_side == FluidSide::left ? "left" : "right");
    if (s.type != WallSpec::Type::generator)
        w.real("offset", s.offset);
    w.out << YAML::EndMap;
}

void write_geometry(Writer& w, const GeometrySpec& g)
{
    w.begin_map("geometry");
    w.begin_list("fluid", g.fluid.empty());
    for (const FluidRegionSpec& f : g.fluid) {
        w.out << YAML::BeginMap;
        if (f.type == FluidRegionSpec::Type::box) {
            w.text("type", "box");
            w.vec("min", f.min);
            w.vec("max", f.max);
        } else {
            w.text("type", "polygon");
            w.points("points", f.points);
        }
        w.vec("velocity", f.velocity);
        w.out << YAML::EndMap;
    }
    w.end_list();
    w.begin_list("walls", g.walls.empty());
    for (const WallSpec& s : g.walls)
        write_wall(w, s);
    w.end_list();
    w.begin_list("inlets", g.inlets.empty());
    for (const InletSpec& in : g.inlets) {
        w.out << YAML::BeginMap;
        w.vec("a", in.a);
        w.vec("b", in.b);
        if (in.discharge > 0)
            w.real("discharge", in.discharge);
        else
            w.real("velocity", in.velocity);
        w.integer("rows", in.rows);
        w.out << YAML::EndMap;
    }
    w.end_list();
    w.begin_list("outlets", g.outlets.empty());
    for (const OutletSpec& o : g.outlets) {
        w.out << YAML::BeginMap;
        const bool seg = o.type == OutletSpec::Type::segment;
        w.text("type", seg ? "segment" : "box");
        w.vec(seg ? "a" : "min", o.a);
        w.vec(seg ? "b" : "max", o.b);
        w.out << YAML::EndMap;
    }
    w.end_list();
    w.end_map();
}

void write_probe(Writer& w, const ProbeSpec& p)
{
    static const char* const types[] = {"pressure", "front", "depth", "head", "discharge", "force"};
    w.out << YAML::BeginMap;
    w.text("name", p.name);
    w.text("type", types[static_cast<int>(p.type)]);
    std::vector<Real> xs;
    for (const Vec2& q : p.points)
        xs.push_back(q[0]);
    switch (p.type) {
    case ProbeSpec::Type::pressure:
        w.points("points", p.points);
        break;
    case ProbeSpec::Type::front:
        w.vec("origin", p.origin);
        w.vec("direction", p.direction);
        break;
    case ProbeSpec::Type::depth:
    case ProbeSpec::Type::head:
        w.reals("x", xs);
        w.real(p.type == ProbeSpec::Type::depth ? "bed" : "datum", p.origin[1]);
        break;
    case ProbeSpec::Type::discharge:
    case ProbeSpec::Type::force:
        w.vec("a", p.a);
        w.vec("b", p.b);
        if (p.type == ProbeSpec::Type::discharge)
            w.real("window", p.window);
        break;
    }
    w.out << YAML::EndMap;
}

void write_run_control(Writer& w, const CaseConfig& c)
{
    w.begin_map("initial");
    w.text("pressure",
           c.initial.pressure == InitialConfig::Pressure::zero ? "zero" : "hydrostatic");
    w.real("jitter", c.initial.jitter);
    w.integer("seed", c.initial.seed);
    w.end_map();
    w.begin_map("output");
    w.real("interval", c.output.interval);
    w.texts("fields", c.output.fields);
    w.text("dir", c.output.dir);
    w.real("checkpoint_interval", c.output.checkpoint_interval);
    w.real("checkpoint_wall_interval", c.output.checkpoint_wall_interval);
    w.real("progress_interval", c.output.progress_interval);
    w.end_map();
    w.begin_map("probes");
    w.integer("every", c.probes_every);
    w.begin_list("list", c.probes.empty());
    for (const ProbeSpec& p : c.probes)
        write_probe(w, p);
    w.end_list();
    w.end_map();
    w.begin_map("solver");
    w.text("ksp_type", c.solver.ksp_type);
    w.text("pc_type", c.solver.pc_type);
    w.real("rtol", c.solver.rtol);
    w.real("atol", c.solver.atol);
    w.integer("max_it", c.solver.max_it);
    w.text("options_file", c.solver.options_file);
    w.text("dry_wall_rows", c.solver.keep_dry_wall_rows ? "keep" : "skip");
    w.real("pc_radius", c.solver.pc_radius);
    w.end_map();
    w.begin_map("guards");
    w.text("leak", c.guards.leak == GuardsConfig::Leak::warn ? "warn" : "stop");
    w.real("min_distance", c.guards.min_distance);
    w.real("max_courant", c.guards.max_courant);
    w.integer("max_retries", c.guards.max_retries);
    w.integer("max_particles", c.guards.max_particles);
    w.end_map();
    w.begin_map("parallel");
    w.text("decomposition",
           c.parallel.decomposition == ParallelConfig::Decomposition::slab ? "slab" : "metis");
    w.real("rebalance_threshold", c.parallel.rebalance_threshold);
    w.integer("rebalance_check", c.parallel.rebalance_check);
    w.integer("ppe_row_weight", c.parallel.ppe_row_weight);
    w.integer("reorder_interval", c.parallel.reorder_interval);
    w.end_map();
}

/// Only when the case has the section; the window only when given (else the last second).
void write_spillway(Writer& w, const SpillwayConfig& s)
{
    if (!s.enabled)
        return;
    w.begin_map("spillway");
    w.text("head_probe", s.head_probe);
    w.text("discharge_probe", s.discharge_probe);
    w.real("height", s.height);
    if (s.window_given)
        w.vec("window", s.window);
    w.end_map();
}

} // namespace

std::string emit_case_yaml(const CaseConfig& c)
{
    Writer w;
    w.out.SetIndent(2);
    w.out << YAML::BeginMap;
    w.text("name", c.name);
    w.real("spacing", c.spacing);
    w.begin_map("physics");
    w.real("density", c.physics.density);
    w.real("viscosity", c.physics.viscosity);
    w.vec("gravity", c.physics.gravity);
    w.end_map();
    write_scheme(w, c.scheme);
    write_time(w, c.time);
    write_geometry(w, c.geometry);
    write_run_control(w, c);
    write_spillway(w, c.spillway);
    w.out << YAML::EndMap;
    return std::string(w.out.c_str()) + "\n";
}

} // namespace mpsflow
