// PressureSolver's KSP configuration: the solver config, the options file, our BoomerAMG
// defaults and the options database, in increasing precedence (see pressure_solver.hpp).
#include "mpsflow/ppe/pressure_solver_impl.hpp"

#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

namespace {

/// Copy the options of `path` into the global database unless already set there, so the
/// command line (already in the database) keeps precedence over the file.
PetscErrorCode merge_options_file(MPI_Comm comm, const char* path)
{
    PetscOptions file_options = nullptr;
    PetscInt n = 0;
    char** names = nullptr;
    char** values = nullptr;

    PetscFunctionBeginUser;
    PetscCall(PetscOptionsCreate(&file_options));
    PetscCall(PetscOptionsInsertFile(comm, file_options, path, PETSC_TRUE));
    PetscCall(PetscOptionsLeftGet(file_options, &n, &names, &values));
    for (PetscInt k = 0; k < n; ++k) {
        const std::string key = std::string("-") + names[k];
        PetscBool set = PETSC_FALSE;
        PetscCall(PetscOptionsHasName(nullptr, nullptr, key.c_str(), &set));
        if (!set) PetscCall(PetscOptionsSetValue(nullptr, key.c_str(), values[k]));
    }
    PetscCall(PetscOptionsLeftRestore(file_options, &n, &names, &values));
    PetscCall(PetscOptionsDestroy(&file_options));
    PetscFunctionReturn(0);
}

} // namespace

void validate_config(MPI_Comm comm, const SolverConfig& config)
{
    void (*ksp_create)(void) = nullptr;
    void (*pc_create)(void) = nullptr;
    throw_on_petsc_error(KSPInitializePackage(), "KSPInitializePackage");
    throw_on_petsc_error(PCInitializePackage(), "PCInitializePackage");
    throw_on_petsc_error(PetscFunctionListFind(KSPList, config.ksp_type.c_str(), &ksp_create),
                         "PetscFunctionListFind");
    throw_on_petsc_error(PetscFunctionListFind(PCList, config.pc_type.c_str(), &pc_create),
                         "PetscFunctionListFind");
    if (!ksp_create)
        throw InputError("", "solver.ksp_type",
                         "unknown PETSc KSP type '" + config.ksp_type + "'");
    if (!pc_create)
        throw InputError("", "solver.pc_type", "unknown PETSc PC type '" + config.pc_type + "'");
    if (!(config.rtol >= 0 && config.rtol < 1))
        throw InputError("", "solver.rtol", "must be in [0, 1)");
    if (!(config.atol >= 0)) throw InputError("", "solver.atol", "must be >= 0");
    if (config.max_it < 1) throw InputError("", "solver.max_it", "must be >= 1");
    if (config.options_file.empty()) return;
    int rank = 0, readable = 0;
    MPI_Comm_rank(comm, &rank);
    if (rank == 0) readable = std::ifstream(config.options_file).good() ? 1 : 0;
    MPI_Bcast(&readable, 1, MPI_INT, 0, comm); // PETSc reads the file on rank 0 only
    if (!readable)
        throw InputError("", "solver.options_file",
                         "cannot read PETSc options file '" + config.options_file + "'");
}

namespace {

/// A default for BoomerAMG: `values` are set unless the user set any of `guards`.
struct AmgDefault {
    std::vector<const char*> guards;
    std::vector<std::pair<const char*, const char*>> values;
};

/// BoomerAMG defaults for the MPS pressure matrix (see pressure_solver.hpp).
const std::vector<AmgDefault>& amg_defaults()
{
    static const std::vector<AmgDefault> defaults = {
        {{"-ppe_pc_hypre_boomeramg_coarsen_type"},
         {{"-ppe_pc_hypre_boomeramg_coarsen_type", "HMIS"}}},
        {{"-ppe_pc_hypre_boomeramg_interp_type"},
         {{"-ppe_pc_hypre_boomeramg_interp_type", "direct"}}},
        {{"-ppe_pc_hypre_boomeramg_relax_type_all", "-ppe_pc_hypre_boomeramg_relax_type_down",
          "-ppe_pc_hypre_boomeramg_relax_type_up"},
         {{"-ppe_pc_hypre_boomeramg_relax_type_down", "SOR/Jacobi"},
          {"-ppe_pc_hypre_boomeramg_relax_type_up", "backward-SOR/Jacobi"}}},
    };
    return defaults;
}

/// Whether the KSP will use hypre's BoomerAMG: the options database (-ppe_pc_type,
/// -ppe_pc_hypre_type) wins over the configured pc_type.
PetscErrorCode uses_boomeramg(const SolverConfig& config, bool& result)
{
    char pc_type[64] = "", hypre_type[64] = "";
    PetscBool set = PETSC_FALSE;

    PetscFunctionBeginUser;
    PetscCall(PetscOptionsGetString(nullptr, nullptr, "-ppe_pc_type", pc_type, sizeof pc_type,
                                    &set));
    const std::string pc = set ? pc_type : config.pc_type;
    PetscCall(PetscOptionsGetString(nullptr, nullptr, "-ppe_pc_hypre_type", hypre_type,
                                    sizeof hypre_type, &set));
    result = pc == PCHYPRE && (!set || std::string(hypre_type) == "boomeramg");
    PetscFunctionReturn(0);
}

/// Put the BoomerAMG defaults the user did not set into the options database; their names
/// go to `added` (to be cleared again once the KSP has read them).
PetscErrorCode add_amg_defaults(std::vector<std::string>& added)
{
    PetscFunctionBeginUser;
    for (const AmgDefault& d : amg_defaults()) {
        bool user_set = false;
        for (const char* guard : d.guards) {
            PetscBool set = PETSC_FALSE;
            PetscCall(PetscOptionsHasName(nullptr, nullptr, guard, &set));
            user_set = user_set || set;
        }
        if (user_set) continue;
        for (const auto& [name, value] : d.values) {
            PetscCall(PetscOptionsSetValue(nullptr, name, value));
            added.emplace_back(name);
        }
    }
    PetscFunctionReturn(0);
}

} // namespace

PetscErrorCode PressureSolver::Impl::create_ksp(const SolverConfig& config)
{
    PC pc = nullptr;

    PetscFunctionBeginUser;
    PetscCall(KSPCreate(comm, &ksp));
    PetscCall(KSPSetOptionsPrefix(ksp, "ppe_"));
    PetscCall(KSPSetType(ksp, config.ksp_type.c_str()));
    PetscCall(KSPGetPC(ksp, &pc));
    PetscCall(PCSetType(pc, config.pc_type.c_str()));
    if (config.pc_type == PCHYPRE) PetscCall(PCHYPRESetType(pc, "boomeramg"));
    PetscCall(KSPSetTolerances(ksp, config.rtol, config.atol, PETSC_DEFAULT, config.max_it));
    PetscCall(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE));
    if (!config.options_file.empty())
        PetscCall(merge_options_file(comm, config.options_file.c_str()));
    // Our BoomerAMG defaults sit below the options file and the command line: they enter the
    // database only where neither set the option, and leave it once the KSP has read them
    // (so provenance's option list shows what the user gave).
    bool boomeramg = false;
    std::vector<std::string> added;
    PetscCall(uses_boomeramg(config, boomeramg));
    if (boomeramg) PetscCall(add_amg_defaults(added));
    const PetscErrorCode code = KSPSetFromOptions(ksp);
    for (const std::string& name : added) PetscCall(PetscOptionsClearValue(nullptr, name.c_str()));
    PetscCall(code);
    PetscInt refresh = 0;
    PetscBool set = PETSC_FALSE;
    // The sparser preconditioning matrix (set_pc_drop) is for BoomerAMG under a Krylov method
    // only: with another PC (a direct factorisation, say) the user asked for that PC of A, and
    // under preonly P's solution would be returned as A's.
    PetscBool hypre = PETSC_FALSE, preonly = PETSC_FALSE;
    const char* hypre_type = nullptr;
    PetscCall(KSPGetPC(ksp, &pc));
    PetscCall(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(pc), PCHYPRE, &hypre));
    if (hypre) PetscCall(PCHYPREGetType(pc, &hypre_type));
    PetscCall(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(ksp), KSPPREONLY, &preonly));
    pc_drop_applies = hypre && hypre_type && std::string(hypre_type) == "boomeramg" && !preonly;
    PetscCall(PetscOptionsGetInt(nullptr, nullptr, "-ppe_pc_refresh", &refresh, &set));
    if (set) { // validated by the constructor
        pc_refresh = static_cast<int>(refresh);
        pc_refresh_from_options = true;
    }
    PetscFunctionReturn(0);
}

} // namespace mpsflow
