#include "BoomerAmg.hpp"

#include "HypreSession.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/HaloExchange.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>

#include <algorithm>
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

// Measured with pressureSolveBench (README): see AmgSettings::addParameters.
constexpr int defaultSetupReuse = 1;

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
      coarsestElimination(dict.get<std::string>("coarsest") == "GaussianElimination"),
      setupReuse(dict.get<int>("setupReuse")), setupReuseGrowth(dict.get<double>("setupReuseGrowth")) {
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
    if (setupReuse < 1)
        dict.fail("expected setupReuse >= 1 (1: a new set-up for every new matrix), found " + std::to_string(setupReuse),
                  "setupReuse");
    if (!(setupReuseGrowth >= 1.0))
        dict.fail("expected setupReuseGrowth >= 1, found " + Dict::show(dict.json().at("setupReuseGrowth")),
                  "setupReuseGrowth");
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
                "domain's singular matrix) or hypre's Gaussian elimination")
        .optional("setupReuse", ParamType::integer, defaultSetupReuse, "",
                  "matrices (new values, same pattern) one hierarchy serves, the later ones preconditioned by the "
                  "hierarchy of the first (1: a new set-up whenever the values change)")
        .optional("setupReuseGrowth", ParamType::number, 1.5, "",
                  "a reused hierarchy is set up again after a solve with more than this times the iterations of the "
                  "solve after its set-up (amg: at once when a cycle does not reduce the residual)");
}

struct BoomerAmg::State {
    HYPRE_Solver solver = nullptr;
    HYPRE_IJMatrix ij = nullptr;
    HYPRE_ParCSRMatrix A = nullptr;
    HYPRE_IJVector ijB = nullptr, ijX = nullptr;
    HYPRE_ParVector b = nullptr, x = nullptr;
    const parallel::Communicator* owner;  ///< the communicator of the matrices
    MPI_Comm comm;
    HYPRE_Int n = 0;        ///< rows of this rank (the owned rows)
    HYPRE_BigInt first = 0;  ///< global number of its first row
    double offDiagonalsPerRow = 0.0;  ///< over the rows of every rank
    // The pattern in hypre's index types, kept for the refills.
    std::vector<HYPRE_Int> ncols, rowIndexes;
    std::vector<HYPRE_BigInt> rows, cols;
    std::vector<double> zeros;  ///< the initial guess of a preconditioning cycle

    State(const AmgSettings& s, const parallel::Communicator& c) : owner(&c), comm(hypreCommunicator(c)) {
        // hypreCommunicator() above: MPI and hypre started before the first hypre call.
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
        check(HYPRE_IJVectorCreate(comm, first, first + n - 1, &v), "IJVectorCreate");
        HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
        check(HYPRE_IJVectorInitialize(v), "IJVectorInitialize");
        check(HYPRE_IJVectorSetValues(v, n, rows.data(), zeros.data()), "IJVectorSetValues");
        check(HYPRE_IJVectorAssemble(v), "IJVectorAssemble");
        return v;
    }

    /// A new hypre matrix with the pattern and values of M's owned rows, and
    /// the vectors. Collective.
    void build(const CsrMatrix& M) {
        destroyMatrix();
        const parallel::Communicator& c = M.communicator();
        const Index nOwned = M.nOwnedRows();
        const auto start = M.rowStart();
        const auto columns = M.columns();
        const Index nEntries = start[nOwned];  // the owned rows come first
        // Row counts of every rank, summed: this rank's first row, and the totals.
        std::vector<std::int64_t> counts(2 * static_cast<std::size_t>(c.size()), 0);
        counts[2 * c.rank()] = nOwned;
        counts[2 * c.rank() + 1] = nEntries;
        c.sum(counts);
        std::int64_t firstRow = 0, nGlobalRows = 0, nGlobalEntries = 0;
        for (int r = 0; r < c.size(); ++r) {
            if (r < c.rank()) firstRow += counts[2 * r];
            nGlobalRows += counts[2 * r];
            nGlobalEntries += counts[2 * r + 1];
        }
        // Debian's hypre has 32-bit indices (no HYPRE_BIGINT).
        if (nGlobalEntries > std::numeric_limits<HYPRE_Int>::max())
            throw std::runtime_error("the matrix has " + std::to_string(nGlobalEntries) +
                                     " non-zeros, more than this hypre's 32-bit indices hold");
        n = static_cast<HYPRE_Int>(nOwned);
        first = static_cast<HYPRE_BigInt>(firstRow);
        offDiagonalsPerRow =
            nGlobalRows > 0 ? static_cast<double>(nGlobalEntries - nGlobalRows) / static_cast<double>(nGlobalRows) : 0.0;

        // Global numbers of every local row: the owned ones here, the ghosts'
        // from their owners.
        std::vector<double> global(static_cast<std::size_t>(M.nRows()), -1.0);
        for (Index i = 0; i < nOwned; ++i) global[i] = static_cast<double>(firstRow + i);
        if (M.partition() != nullptr) parallel::HaloExchange(*M.mesh()).update(global);

        ncols.resize(static_cast<std::size_t>(n));
        rowIndexes.resize(static_cast<std::size_t>(n));
        rows.resize(static_cast<std::size_t>(n));
        cols.resize(static_cast<std::size_t>(nEntries));
        std::vector<HYPRE_Int> onRank(static_cast<std::size_t>(n), 0), offRank(static_cast<std::size_t>(n), 0);
        for (HYPRE_Int i = 0; i < n; ++i) {
            ncols[i] = static_cast<HYPRE_Int>(start[i + 1] - start[i]);
            rowIndexes[i] = static_cast<HYPRE_Int>(start[i]);
            rows[i] = first + i;
            for (Index k = start[i]; k < start[i + 1]; ++k) {
                const double g = global[columns[k]];
                if (!(g >= 0.0)) throw std::runtime_error("a ghost column without the global number of its owner");
                cols[k] = static_cast<HYPRE_BigInt>(g);
                ++(columns[k] < nOwned ? onRank[i] : offRank[i]);
            }
        }
        zeros.assign(static_cast<std::size_t>(n), 0.0);

        check(HYPRE_IJMatrixCreate(comm, first, first + n - 1, first, first + n - 1, &ij), "IJMatrixCreate");
        HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
        // hypre's "diagonal block" is this rank's columns, "off-diagonal" the ghosts'.
        check(HYPRE_IJMatrixSetDiagOffdSizes(ij, onRank.data(), offRank.data()), "IJMatrixSetDiagOffdSizes");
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

    /// New values into the same pattern (the owned rows' values come first
    /// in M's). Once assembled, hypre writes them in place into its CSR
    /// arrays (no allocation).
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
    const parallel::Communicator& comm = A.communicator();
    // Agreed over the ranks: a new pattern somewhere, new values somewhere.
    // One rank's values may stay while another's change; all set up together.
    double changed[2] = {A.patternId() != builtPattern_ ? 1.0 : 0.0,
                         A.patternId() != seenPattern_ || A.valuesId() != seenValues_ ? 1.0 : 0.0};
    comm.max(changed);
    // A reused hierarchy found too slow is replaced even for the same values.
    if (changed[1] == 0.0 && !(stale_ && reuseEnded_)) return -1;

    const auto a = A.values();
    const auto diag = A.diagSlot();
    Index bad = -1;
    for (Index c = 0; c < A.nOwnedRows() && bad < 0; ++c)
        if (!(a[diag[c]] > 0.0) || !std::isfinite(a[diag[c]])) bad = c;
    if (comm.any(bad >= 0)) {
        // Its global number (rows numbered rank by rank, as hypre's).
        std::vector<std::int64_t> counts(static_cast<std::size_t>(comm.size()), 0);
        counts[comm.rank()] = A.nOwnedRows();
        comm.sum(counts);
        std::int64_t first = 0;
        for (int r = 0; r < comm.rank(); ++r) first += counts[r];
        seenPattern_ = seenValues_ = 0;  // the next call looks again
        return static_cast<Index>(comm.max(bad >= 0 ? static_cast<double>(first + bad) : -1.0));
    }

    // hypre (and MPI) start at the first set-up, not at construction: `numels
    // check` builds the solvers and should not start MPI.
    if (!state_ || state_->owner != &comm) {
        state_.reset();
        builtPattern_ = 0;
        state_ = std::make_unique<State>(settings_, comm);
        changed[0] = 1.0;
    }
    State& s = *state_;
    seenPattern_ = seenValues_ = 0;  // until this call succeeds
    if (changed[0] != 0.0) {
        builtPattern_ = 0;
        valuesServed_ = 0;
        s.build(A);
        builtPattern_ = A.patternId();
        ++matrixBuilds_;
        setupHierarchy();
    } else if (valuesServed_ > 0 && valuesServed_ < settings_.setupReuse && !reuseEnded_) {
        // hypre's matrix keeps the values of the set-up: the hierarchy is one
        // consistent (symmetric) operator, only a little off A.
        ++valuesServed_;
        ++reuses_;
        stale_ = true;
    } else {
        refresh(A);
    }
    seenPattern_ = A.patternId();
    seenValues_ = A.valuesId();
    return -1;
}

void BoomerAmg::refresh(const CsrMatrix& A) {
    state_->refill(A);
    setupHierarchy();
}

void BoomerAmg::setupHierarchy() {
    State& s = *state_;
    // hypre's advice: 0.25 for 2-D Laplacians (5-point), 0.5 for 3-D (7-point).
    threshold_ = settings_.strongThreshold.value_or(s.offDiagonalsPerRow < 4.5 ? 0.25 : 0.5);
    HYPRE_BoomerAMGSetStrongThreshold(s.solver, threshold_);
    valuesServed_ = 0;  // until the set-up succeeds
    check(HYPRE_BoomerAMGSetup(s.solver, s.A, s.b, s.x), "BoomerAMGSetup");
    valuesServed_ = 1;
    stale_ = false;
    reuseEnded_ = false;
    ++setups_;
}

bool BoomerAmg::worthKeeping(int iterations) const {
    return iterations <= settings_.setupReuseGrowth * std::max(referenceIterations_, 1);
}

void BoomerAmg::solved(int iterations) {
    if (!stale_)
        referenceIterations_ = iterations;
    else if (!worthKeeping(iterations))
        reuseEnded_ = true;
}

std::int64_t BoomerAmg::firstRow() const { return state_ ? state_->first : 0; }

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
