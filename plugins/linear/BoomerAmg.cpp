#include "BoomerAmg.hpp"

#include "HypreSession.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace numels::linear {

namespace {

// hypre's numbers for the names of case.json (HYPRE_parcsr_ls.h).
int coarsenTypeOf(const std::string& name) {
    if (name == "HMIS") return 10;
    if (name == "PMIS") return 8;
    if (name == "Falgout") return 6;
    if (name == "CLJP") return 0;
    return 3;  // RugeStueben: classical, with the third pass on processor boundaries
}

int interpTypeOf(const std::string& name) {
    if (name == "extended+i") return 6;
    if (name == "extended") return 14;
    if (name == "standard") return 8;
    if (name == "classical") return 0;
    if (name == "direct") return 3;
    if (name == "multipass") return 4;
    return 13;  // FF1
}

// Down and up sweeps. The forward/backward pairs make the V-cycle a
// symmetric operator, as a CG preconditioner must be.
std::pair<int, int> relaxTypesOf(const std::string& name) {
    if (name == "l1GaussSeidel") return {13, 14};
    if (name == "hybridGaussSeidel") return {3, 4};
    if (name == "symmetricGaussSeidel") return {6, 6};
    if (name == "l1SymmetricGaussSeidel") return {8, 8};
    if (name == "l1Jacobi") return {18, 18};
    return {16, 16};  // Chebyshev
}

void check(HYPRE_Int code, const char* call) {
    if (code == 0) return;
    char text[1024] = {};
    HYPRE_DescribeError(code, text);
    HYPRE_ClearAllErrors();  // hypre's error flag is global and sticky
    throw std::runtime_error(std::string("hypre's ") + call + " failed: " + text);
}

}  // namespace

AmgSettings::AmgSettings(const Dict& dict)
    : coarsenType(coarsenTypeOf(dict.get<std::string>("coarsening"))),
      interpType(interpTypeOf(dict.get<std::string>("interpolation"))),
      interpMaxElements(dict.get<int>("pMaxElements")), sweeps(dict.get<int>("sweeps")),
      maxLevels(dict.get<int>("maxLevels")), aggressiveLevels(dict.get<int>("aggressiveLevels")),
      cycleType(dict.get<std::string>("cycle") == "W" ? 2 : 1),
      coarsestElimination(dict.get<std::string>("coarsest") == "GaussianElimination") {
    std::tie(relaxDown, relaxUp) = relaxTypesOf(dict.get<std::string>("smoother"));
    if (interpMaxElements < 0)
        dict.fail("expected pMaxElements >= 0 (0: no truncation), found " + std::to_string(interpMaxElements),
                  "pMaxElements");
    if (sweeps < 1 || sweeps > 100)
        dict.fail("expected 1 <= sweeps <= 100, found " + std::to_string(sweeps), "sweeps");
    // One level would be Gaussian elimination of the whole matrix.
    if (maxLevels < 2 || maxLevels > 100)
        dict.fail("expected 2 <= maxLevels <= 100, found " + std::to_string(maxLevels), "maxLevels");
    if (aggressiveLevels < 0 || aggressiveLevels >= maxLevels)
        dict.fail("expected 0 <= aggressiveLevels < maxLevels (" + std::to_string(maxLevels) + "), found " +
                      std::to_string(aggressiveLevels),
                  "aggressiveLevels");
    if (dict.has("strongThreshold")) {
        const double t = dict.get<double>("strongThreshold");
        if (!(t > 0.0 && t < 1.0))
            dict.fail("expected 0 < strongThreshold < 1, found " + Dict::show(dict.json().at("strongThreshold")),
                      "strongThreshold");
        strongThreshold = t;
    }
}

ParamSpec AmgSettings::parameters() {
    ParamSpec spec;
    addParameters(spec);
    return spec;
}

void AmgSettings::addParameters(ParamSpec& spec) {
    spec.choice("coarsening", {"HMIS", "PMIS", "Falgout", "CLJP", "RugeStueben"}, "HMIS",
                "coarse-grid selection (hypre's default HMIS; PMIS coarser and cheaper, Falgout/RugeStueben classical)")
        .choice("interpolation", {"extended+i", "extended", "standard", "classical", "direct", "multipass", "FF1"},
                "extended+i", "interpolation operator (extended+i: distance two, hypre's default with HMIS)")
        .optional("pMaxElements", ParamType::integer, 4, "",
                  "interpolation P truncated to at most this many coarse points a fine point (0: no truncation)")
        .choice("smoother", {"l1GaussSeidel", "hybridGaussSeidel", "symmetricGaussSeidel", "l1SymmetricGaussSeidel",
                             "l1Jacobi", "Chebyshev"},
                "l1GaussSeidel",
                "relaxation: Gauss-Seidel forward going down and backward going up (l1, hybrid), symmetric sweeps, "
                "l1-Jacobi or Chebyshev")
        .optional("sweeps", ParamType::integer, 1, "", "smoothing sweeps on each level before and after the coarse correction")
        .optional("strongThreshold", ParamType::number, "",
                  "a_ij is a strong connection when -a_ij >= this times max -a_ik; absent: 0.25 for a 2-D stencil "
                  "(< 4.5 neighbours a row on average), 0.5 for a 3-D one (hypre's advice)")
        .optional("maxLevels", ParamType::integer, 25, "", "at most this many levels, the finest included")
        .optional("aggressiveLevels", ParamType::integer, 1, "",
                  "levels of aggressive coarsening from the finest (hypre's default 0; 1 halves the set-up and the "
                  "cost of a two-phase p_rgh solve for 25 % more cycles)")
        .choice("cycle", {"V", "W"}, "V", "multigrid cycle")
        .choice("coarsest", {"symmetricGaussSeidel", "GaussianElimination"}, "symmetricGaussSeidel",
                "the coarsest level (at most 9 points): two l1 symmetric Gauss-Seidel sweeps (also for a closed "
                "domain's singular matrix) or hypre's Gaussian elimination");
}

struct BoomerAmg::State {
    HYPRE_Solver solver = nullptr;
    HYPRE_IJMatrix ij = nullptr;
    HYPRE_ParCSRMatrix A = nullptr;
    HYPRE_IJVector ijB = nullptr, ijX = nullptr;
    HYPRE_ParVector b = nullptr, x = nullptr;
    HYPRE_Int n = 0;
    // The pattern in hypre's index types, kept for the refills.
    std::vector<HYPRE_Int> ncols, rowIndexes;
    std::vector<HYPRE_BigInt> rows, cols;
    std::vector<double> zeros;  ///< the initial guess of a preconditioning cycle

    explicit State(const AmgSettings& s) {
        hypreCommunicator();  // MPI and hypre started before the first hypre call
        check(HYPRE_BoomerAMGCreate(&solver), "BoomerAMGCreate");
        HYPRE_BoomerAMGSetPrintLevel(solver, 0);
        HYPRE_BoomerAMGSetLogging(solver, 0);
        // One cycle a call, no convergence test of hypre's: numels counts and
        // stops the iterations with its own residual (LinearSolver.hpp).
        HYPRE_BoomerAMGSetMaxIter(solver, 1);
        HYPRE_BoomerAMGSetTol(solver, 0.0);
        HYPRE_BoomerAMGSetCoarsenType(solver, s.coarsenType);
        HYPRE_BoomerAMGSetInterpType(solver, s.interpType);
        HYPRE_BoomerAMGSetPMaxElmts(solver, s.interpMaxElements);
        HYPRE_BoomerAMGSetCycleRelaxType(solver, s.relaxDown, 1);
        HYPRE_BoomerAMGSetCycleRelaxType(solver, s.relaxUp, 2);
        if (s.coarsestElimination) {
            HYPRE_BoomerAMGSetCycleRelaxType(solver, 9, 3);
        } else {
            // The coarsest grid has at most 9 points: two symmetric sweeps
            // converge it as well as an exact solve here, and stay finite on
            // a closed domain's singular coarse matrix, where elimination
            // divides by a round-off pivot and breaks pcg's CG.
            HYPRE_BoomerAMGSetCycleRelaxType(solver, 8, 3);
            HYPRE_BoomerAMGSetCycleNumSweeps(solver, 2, 3);
        }
        HYPRE_BoomerAMGSetCycleNumSweeps(solver, s.sweeps, 1);
        HYPRE_BoomerAMGSetCycleNumSweeps(solver, s.sweeps, 2);
        HYPRE_BoomerAMGSetMaxLevels(solver, s.maxLevels);
        HYPRE_BoomerAMGSetAggNumLevels(solver, s.aggressiveLevels);
        HYPRE_BoomerAMGSetCycleType(solver, s.cycleType);
        check(HYPRE_GetError(), "BoomerAMG parameter setting");
    }
    ~State() {
        destroyMatrix();
        if (solver != nullptr) HYPRE_BoomerAMGDestroy(solver);
    }
    State(const State&) = delete;
    State& operator=(const State&) = delete;

    void destroyMatrix() {
        if (ij != nullptr) HYPRE_IJMatrixDestroy(ij);
        if (ijB != nullptr) HYPRE_IJVectorDestroy(ijB);
        if (ijX != nullptr) HYPRE_IJVectorDestroy(ijX);
        ij = nullptr;
        ijB = ijX = nullptr;
        A = nullptr;
        b = x = nullptr;
    }

    HYPRE_IJVector makeVector() const {
        HYPRE_IJVector v = nullptr;
        check(HYPRE_IJVectorCreate(hypreCommunicator(), 0, n - 1, &v), "IJVectorCreate");
        HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
        check(HYPRE_IJVectorInitialize(v), "IJVectorInitialize");
        check(HYPRE_IJVectorSetValues(v, n, rows.data(), zeros.data()), "IJVectorSetValues");
        check(HYPRE_IJVectorAssemble(v), "IJVectorAssemble");
        return v;
    }

    /// A new hypre matrix with A's pattern and values, and the vectors.
    void build(const CsrMatrix& M) {
        destroyMatrix();
        // Debian's hypre has 32-bit indices (no HYPRE_BIGINT).
        if (static_cast<std::int64_t>(M.nNonZeros()) > std::numeric_limits<HYPRE_Int>::max())
            throw std::runtime_error("the matrix has " + std::to_string(M.nNonZeros()) +
                                     " non-zeros, more than this hypre's 32-bit indices hold");
        n = static_cast<HYPRE_Int>(M.nRows());
        const auto start = M.rowStart();
        ncols.resize(static_cast<std::size_t>(n));
        rowIndexes.resize(static_cast<std::size_t>(n));
        rows.resize(static_cast<std::size_t>(n));
        for (HYPRE_Int i = 0; i < n; ++i) {
            ncols[i] = static_cast<HYPRE_Int>(start[i + 1] - start[i]);
            rowIndexes[i] = static_cast<HYPRE_Int>(start[i]);
            rows[i] = i;
        }
        cols.assign(M.columns().begin(), M.columns().end());
        zeros.assign(static_cast<std::size_t>(n), 0.0);

        const MPI_Comm comm = hypreCommunicator();
        check(HYPRE_IJMatrixCreate(comm, 0, n - 1, 0, n - 1, &ij), "IJMatrixCreate");
        HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
        // Every column is on this process: all of a row is hypre's "diagonal block".
        const std::vector<HYPRE_Int> noOffProcess(static_cast<std::size_t>(n), 0);
        check(HYPRE_IJMatrixSetDiagOffdSizes(ij, ncols.data(), noOffProcess.data()), "IJMatrixSetDiagOffdSizes");
        check(HYPRE_IJMatrixInitialize(ij), "IJMatrixInitialize");
        refill(M);
        check(HYPRE_IJMatrixAssemble(ij), "IJMatrixAssemble");
        void* object = nullptr;
        check(HYPRE_IJMatrixGetObject(ij, &object), "IJMatrixGetObject");
        A = static_cast<HYPRE_ParCSRMatrix>(object);

        ijB = makeVector();
        ijX = makeVector();
        check(HYPRE_IJVectorGetObject(ijB, &object), "IJVectorGetObject");
        b = static_cast<HYPRE_ParVector>(object);
        check(HYPRE_IJVectorGetObject(ijX, &object), "IJVectorGetObject");
        x = static_cast<HYPRE_ParVector>(object);
    }

    /// New values into the same pattern. Once assembled, hypre writes them in
    /// place into its CSR arrays (no allocation).
    void refill(const CsrMatrix& M) {
        check(HYPRE_IJMatrixSetValues2(ij, n, ncols.data(), rows.data(), rowIndexes.data(), cols.data(),
                                       M.values().data()),
              "IJMatrixSetValues2");
    }

    void set(HYPRE_IJVector v, const double* values) {
        check(HYPRE_IJVectorSetValues(v, n, rows.data(), values), "IJVectorSetValues");
    }
    void get(HYPRE_IJVector v, double* values) {
        check(HYPRE_IJVectorGetValues(v, n, rows.data(), values), "IJVectorGetValues");
    }
};

BoomerAmg::BoomerAmg(const AmgSettings& settings) : settings_(settings) {}

BoomerAmg::~BoomerAmg() = default;

Index BoomerAmg::setup(const CsrMatrix& A) {
    if (A.patternId() == setupPattern_ && A.valuesId() == setupValues_) return -1;
    const auto a = A.values();
    const auto diag = A.diagSlot();
    for (Index c = 0; c < A.nRows(); ++c)
        if (!(a[diag[c]] > 0.0) || !std::isfinite(a[diag[c]])) return c;

    // hypre (and MPI) start at the first set-up, not at construction: `numels
    // check` builds the solvers and should not start MPI.
    if (!state_) state_ = std::make_unique<State>(settings_);
    State& s = *state_;
    setupPattern_ = setupValues_ = 0;  // until the set-up succeeds
    if (A.patternId() != builtPattern_) {
        builtPattern_ = 0;
        s.build(A);
        builtPattern_ = A.patternId();
        ++matrixBuilds_;
    } else {
        s.refill(A);
    }
    // hypre's advice: 0.25 for 2-D Laplacians (5-point), 0.5 for 3-D (7-point).
    const double offDiagonalsPerRow =
        A.nRows() > 0 ? static_cast<double>(A.nNonZeros() - A.nRows()) / static_cast<double>(A.nRows()) : 0.0;
    threshold_ = settings_.strongThreshold.value_or(offDiagonalsPerRow < 4.5 ? 0.25 : 0.5);
    HYPRE_BoomerAMGSetStrongThreshold(s.solver, threshold_);
    check(HYPRE_BoomerAMGSetup(s.solver, s.A, s.b, s.x), "BoomerAMGSetup");
    setupPattern_ = A.patternId();
    setupValues_ = A.valuesId();
    ++setups_;
    return -1;
}

void BoomerAmg::start(std::span<const double> b, std::span<const double> x) {
    state_->set(state_->ijB, b.data());
    state_->set(state_->ijX, x.data());
}

void BoomerAmg::cycle(std::span<double> x) {
    State& s = *state_;
    check(HYPRE_BoomerAMGSolve(s.solver, s.A, s.b, s.x), "BoomerAMGSolve");
    s.get(s.ijX, x.data());
}

void BoomerAmg::precondition(std::span<const double> r, std::span<double> z) {
    State& s = *state_;
    s.set(s.ijB, r.data());
    s.set(s.ijX, s.zeros.data());
    check(HYPRE_BoomerAMGSolve(s.solver, s.A, s.b, s.x), "BoomerAMGSolve");
    s.get(s.ijX, z.data());
}

}  // namespace numels::linear
