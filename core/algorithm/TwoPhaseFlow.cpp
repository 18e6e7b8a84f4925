#include "algorithm/TwoPhaseFlow.hpp"

#include "algorithm/BodyCoupling.hpp"
#include "algorithm/MeshFlowView.hpp"
#include "algorithm/Case.hpp"
#include "algorithm/InterfaceGravityTime.hpp"
#include "algorithm/PressureReference.hpp"
#include "algorithm/SavedState.hpp"
#include "fields/BoundaryBuilder.hpp"
#include "fields/CalculatedPatchField.hpp"
#include "fields/CellLocator.hpp"
#include "fields/InitialValues.hpp"
#include "fvm/FluxSums.hpp"
#include "fvm/NonOrthogonalCorrection.hpp"
#include "fvm/VelocityFlux.hpp"
#include "mesh/NormalDistance.hpp"
#include "mesh/PolyMesh.hpp"
#include "motion/MeshPlacement.hpp"
#include "parallel/CollectiveError.hpp"
#include "parallel/GlobalCells.hpp"
#include "parallel/MeshReduce.hpp"
#include "registry/Registrar.hpp"
#include "time/TimeControl.hpp"
#include "waves/CaseWave.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace numels::algorithm {

namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The default of solvers.alpha.weightUpdates for two phases (see the constructor).
constexpr int alphaWeightUpdates = 10;

// Cells of the interface for its Courant number, as interFoam's alphaCourantNo.
bool inInterface(double alpha) { return alpha > 0.01 && alpha < 0.99; }

}  // namespace

TwoPhaseFlow::TwoPhaseFlow(const SolverModeContext& context, const Dict& physicsSection)
    : mesh_(context.mesh), time_(context.time), store_(context.store),
      mixture_(physicsSection.validated(physicsParameters(), "physics")), U_("U", context.mesh, Vec3::Zero()),
      pRgh_("p_rgh", context.mesh, 0.0), p_("p", context.mesh, 0.0), alpha_("alpha", context.mesh, 0.0),
      rho_("rho", context.mesh, 0.0), mu_("mu", context.mesh, 0.0) {
    const Case& c = context.theCase;
    const Dict physics = physicsSection.validated(physicsParameters(), "physics");
    fields::Gravity gravity;
    gravity.g = physics.get<Vec3>("gravity");
    gravity.referenceLevel = physics.get<double>("referenceLevel");
    if (!gravity.g.allFinite() || gravity.g.norm() == 0)
        physics.fail("expected a non-zero gravity vector of 3 numbers", "gravity");
    auto motion = makeCaseMotion(c.dict(), gravity.g);
    if (c.dict().has("bodies")) body_ = std::make_unique<BodyCoupling>(c.dict(), mesh_, *motion);
    grid_ = std::make_unique<GridPlacement>(mesh_, context.store, gravity, std::move(motion), time_.time());
    wave_ = waves::makeCaseWave(c.dict(), gravity, mesh_);
    context.store.setWave(wave_.get());

    const Dict schemes = c.section("schemes").validated(schemesParameters(), "schemes");
    theta_ = schemes.get<std::string>("time") == "Euler" ? 1.0 : 0.5;
    ParamSpec convectionSpec;
    convectionSpec.optional("U", ParamType::any, "Gamma", "", "the scheme for U (family convection)")
        .optional("alpha", ParamType::any, "CICSAM", "", "the scheme for alpha (vof or convection family)");
    const Dict convection = schemes.sub("convection").validated(convectionSpec, "schemes.convection");
    auto convectionU = registry::Registry<fvm::ConvectionScheme>::instance().create({mesh_}, convection.sub("U"));
    auto schemeAlpha = makeAlphaScheme(mesh_, convection.sub("alpha"));
    alphaScheme_ = registry::typeOf(convection.sub("alpha"), "vof scheme");
    gradient_ = registry::Registry<fvm::GradientScheme>::instance().create({mesh_}, schemes.sub("gradient"));
    laplacian_ = std::make_unique<fvm::Laplacian>(mesh_, fvm::readNonOrthogonalCorrection(schemes), *gradient_);
    reconstruction_ = std::make_unique<fvm::FaceReconstruction>(mesh_);

    const Dict solvers = c.section("solvers").validated(solverParameters(), "solvers");
    auto solverU = linear::makeLinearSolver("U", solvers.sub("U"), mesh_);
    auto solverP = linear::makeLinearSolver("p_rgh", solvers.sub("p_rgh"), mesh_);
    // alpha's weights frozen after 10 iterations: updated to the end, the
    // iterations stall on the scheme's switches (at the limit of 50 in a third
    // of the steps of cases/damBreakObstacle, 28 a step); frozen after 10, 9.8
    // a step and 30 % less time in all. Frozen after 4 is faster still but
    // leaves alpha 1e-4 out of [0, 1] on the dam break.
    const Dict alphaSettings =
        solvers.sub("alpha").validated(AlphaEquation::parameters(alphaWeightUpdates), "solvers.alpha");
    outer_ = OuterCorrectors::fromSolvers(solvers);
    const int nNonOrth = solvers.get<int>("nNonOrthogonalCorrectors");
    if (nNonOrth < 0) solvers.fail("expected 0 or more", "nNonOrthogonalCorrectors");
    pRefCell_ = pressureReferenceCell(mesh_, solvers);  // -1 on the ranks that do not own it
    pRefValue_ = solvers.get<double>("pRefValue");

    const Index nC = mesh_.nCells(), nF = mesh_.nFaces();
    for (auto* v : {&flux_, &alphaFace_, &massFlux_, &rhoFace_, &inverseRhoFace_, &muFace_, &bodyForce_,
                    &pressureCoefficient_})
        v->assign(nF, 0.0);
    work_.assign(nC, 0.0);
    for (auto* v : {&acceleration_, &transpose_, &Upass_, &gradRho_}) v->assign(nC, Vec3::Zero());

    // Conditions (inletOutlet) and functions see the flux through the moving faces.
    context.store.addFaceScalar("phi", &grid_->convecting(flux_));
    context.store.addFaceScalar("rhoPhi", &massFlux_);
    context.store.addFaceScalar("ghSnGradRho", &bodyForce_);
    for (auto* f : {&pRgh_, &p_, &alpha_, &rho_, &mu_}) context.store.addScalar(f->name(), f);
    context.store.addVector("U", &U_);

    ParamSpec initialSpec;
    initialSpec.required("alpha", ParamType::object, "", "initial volume fraction of phase1: value, regions")
        .optional("U", ParamType::object, nlohmann::json{{"value", {0, 0, 0}}}, "", "initial velocity")
        .optional("p_rgh", ParamType::object, nlohmann::json{{"value", 0}}, "Pa",
                  "initial p_rgh (the pressure equation finds it from the first step)");
    const Dict initial = c.section("initial").validated(initialSpec, "initial");
    fields::setInitialValues(alpha_, initial.sub("alpha"));
    fields::setInitialValues(U_, initial.sub("U"));
    // Initial velocities are inertial; regions and positions are in mesh coordinates.
    if (grid_->moving())
        parallel::forEach(nC, [&](Index cell) { U_[cell] = grid_->placement().toMeshVector(U_[cell]); });
    fields::setInitialValues(pRgh_, initial.sub("p_rgh"));
    fields::requireVolumeFraction(alpha_, initial.sub("alpha"));

    // Boundaries: alpha first, as rho on the boundary and the pressure
    // conditions (p_rgh from a total or static p) follow from it.
    const Dict boundary = c.section("boundary");
    fields::checkBoundarySection(boundary, mesh_, {"U", "p_rgh", "alpha"});
    for (auto* f : {&p_, &rho_, &mu_}) makeCalculatedBoundary(*f, context.store);
    fields::buildBoundary(alpha_, boundary, context.store);
    alpha_.updateBoundary(time_.time());
    mixture_.update(alpha_, rho_, mu_);
    fields::buildBoundary(U_, boundary, context.store);
    fields::buildBoundary(pRgh_, boundary, context.store);

    alphaEquation_ = std::make_unique<AlphaEquation>(alpha_, std::move(schemeAlpha), theta_, alphaSettings);
    momentum_ = std::make_unique<MomentumPredictor>(U_, std::move(convectionU), *gradient_, *laplacian_,
                                                    std::move(solverU), theta_, solvedDirections(mesh_), context.store);
    momentum_->setInertia(rho_.values());
    momentum_->setExplicitSource(transpose_);
    if (c.dict().has("zones")) {
        zones_ = std::make_unique<waves::Zones>(c.dict().sub("zones"), mesh_, context.store);
        momentum_->setRelaxation(zones_->rate(), zones_->target());
    }
    pressure_ = std::make_unique<PressureCorrector>(pRgh_, *gradient_, *laplacian_, std::move(solverP), nNonOrth,
                                                    pRefCell_, 0.0);
    viscosity_ = std::make_unique<Viscosity>(c, U_, context.store);
    context.store.addFaceScalar("muFace", &muFace_);
    context.store.addSolveStats("U", momentum_->statsPointer());
    context.store.addSolveStats("p_rgh", pressure_->statsPointer());
    context.store.addSolveStats("alpha", alphaEquation_->statsPointer());

    // The initial flux: the interpolated initial velocity.
    U_.updateBoundary(time_.time());
    fvm::velocityFlux(mesh_, U_, flux_);
    // Made divergence-free against the walls: walls that already move at the
    // start (a sine from zero phase, OpenFOAM's SDA, a tow at its speed) in
    // fluid at rest, or a uniform stream started past a fixed hull, whose
    // sloping walls it would cross; the first step's old flux would else
    // carry the mismatch into alpha (1e-3 above 1 beside the Wigley hull).
    pressure_->projectFlux(context.store, flux_);
    updateRelativeFlux();
    updateProperties();
    refreshViscosity(false);
    pRgh_.updateBoundary(time_.time());
    momentum_->syncComponents();
    updateStaticPressure();

    waterVolume0_ = parallel::sumOverCells(mesh_, [&](Index i) { return alpha_[i] * mesh_.geometry().V[i]; });

    gravityTime_ = interfaceGravityTime(mesh_, grid_->gravity().g, mixture_.phase1().rho, mixture_.phase2().rho);
    waterVolume_ = waterVolume0_;

    context.state.add("U", U_.values());
    context.state.add("p_rgh", pRgh_.values());
    context.state.add("alpha", alpha_.values());
    context.state.addFaceFlux("phi", flux_);
    viscosity_->addState(context.state);

    if (body_) {
        // The loads of the start: a free body's first step needs them.
        flowView_ = std::make_unique<MeshFlowView>(mesh_, U_, rho_, grid_->placement());
        body_->measureLoads(p_, U_, mu_, muFace_, grid_->placement());
        body_->accept(*flowView_, time_.time());
        for (auto& [name, values] : grid_->motion().stateArrays()) context.state.addReplicated(name, values);
    }
}

void TwoPhaseFlow::updateProperties() {
    mixture_.update(alpha_, rho_, mu_);
    const auto& g = mesh_.geometry();
    const auto& own = mesh_.owner();
    const auto& nei = mesh_.neighbour();
    const auto& ghFace = grid_->ghFace();
    const auto& split = laplacian_->split();
    const auto& a = split.implicitCoeffs();
    const auto& k = split.correctionVectors();
    const Index nInternal = mesh_.nInternalFaces();
    if (split.corrects()) gradient_->gradientOf(rho_, gradRho_);
    parallel::forEach(nInternal, [&](Index f) {
        const Index o = own[f], n = nei[f];
        rhoFace_[f] = g.w[f] * rho_[o] + (1.0 - g.w[f]) * rho_[n];
        // gh_f snGrad(rho) |S| with the same non-orthogonal split as the
        // p_rgh Laplacian: the correction of p_rgh's face gradient is then
        // balanced by that of gravity (without it, an interface displaced on
        // a skewed mesh drives the air at (rho1/rho2) times the imbalance).
        double snGrad = a[f] * (rho_[n] - rho_[o]);
        if (split.corrects()) snGrad += k[f].dot(g.w[f] * gradRho_[o] + (1.0 - g.w[f]) * gradRho_[n]);
        bodyForce_[f] = ghFace[f] * snGrad;
    });
    for (Index f = nInternal; f < mesh_.nFaces(); ++f) {
        rhoFace_[f] = rho_.boundaryFaceValue(f);
        const bool empty = mesh_.patches()[mesh_.patchOfFace(f)].type == mesh::PatchType::empty;
        bodyForce_[f] = empty ? 0.0
                              : ghFace[f] * g.magSf[f] * (rhoFace_[f] - rho_[own[f]]) /
                                    mesh::flooredNormalDistance(g.Sf[f], g.magSf[f], g.d[f]);
    }
    parallel::forEach(mesh_.nFaces(), [&](Index f) { inverseRhoFace_[f] = 1.0 / rhoFace_[f]; });
    viscosity_->faceValues(mu_, rho_.values(), muFace_);  // the last nu_t and nu_w, with this rho
}

void TwoPhaseFlow::refreshViscosity(bool advance) {
    viscosity_->update(U_, mu_.values(), rho_.values(), advance);
    viscosity_->faceValues(mu_, rho_.values(), muFace_);
}

void TwoPhaseFlow::updateStaticPressure() {
    const auto &ghCell = grid_->ghCell(), &ghFace = grid_->ghFace();
    parallel::forEach(mesh_.nCells(), [&](Index c) { p_[c] = pRgh_[c] + rho_[c] * ghCell[c]; });
    for (Index patch = 0; patch < static_cast<Index>(mesh_.patches().size()); ++patch) {
        auto faces = dynamic_cast<fields::CalculatedPatchField<double>&>(p_.boundary(patch)).faceValues();
        const Index start = mesh_.patches()[patch].start;
        for (Index i = 0; i < static_cast<Index>(faces.size()); ++i)
            faces[i] = pRgh_.boundaryFaceValue(start + i) + rho_.boundaryFaceValue(start + i) * ghFace[start + i];
    }
}

void TwoPhaseFlow::updateMassFlux(double deltaT, bool newFraction) {
    // alpha's face fraction from alpha^n and the current flux, as the
    // transport will take it: the water a face carries never exceeds what
    // its donor cell holds (the scheme's bound), so a light cell is never
    // asked to give more mass than it has.
    const auto& flux = convectingFlux();
    if (newFraction) alphaEquation_->faceFraction(flux, deltaT, alphaFace_);
    const double rho1 = mixture_.phase1().rho, rho2 = mixture_.phase2().rho;
    parallel::forEach(mesh_.nFaces(), [&](Index f) { massFlux_[f] = (rho2 + (rho1 - rho2) * alphaFace_[f]) * flux[f]; });
}

void TwoPhaseFlow::stateRestored(double t) {
    grid_->motion().stateRestored();
    grid_->placeAt(t);
    updateRelativeFlux();
    alpha_.updateBoundary(t);
    alpha_.correctBoundary();
    updateProperties();
    refreshViscosity(false);
    U_.updateBoundary(t);
    pRgh_.updateBoundary(t);
    U_.correctBoundary();
    pRgh_.correctBoundary();
    momentum_->syncComponents();
    updateStaticPressure();
    if (body_) body_->measureLoads(p_, U_, mu_, muFace_, grid_->placement());
}

double TwoPhaseFlow::courant(double deltaT) { return fvm::maxCourant(mesh_, convectingFlux(), deltaT, work_); }

double TwoPhaseFlow::interfaceCourant(double deltaT) {
    fvm::cellCourant(mesh_, convectingFlux(), deltaT, work_);
    double co = 0;
    for (Index c = 0; c < mesh_.nOwnedCells(); ++c)
        if (inInterface(alpha_[c])) co = std::max(co, work_[c]);
    return mesh_.communicator().max(co);
}

void TwoPhaseFlow::beginStep(double t, double deltaT) {
    // Old-time halves with the flux, properties and boundary values of t^n
    // (rho, mu and the face gravity are alpha^n's already: transport, the
    // constructor and stateRestored update them).
    updateMassFlux(deltaT);
    momentum_->beginStep(massFlux_, muFace_, deltaT);
    alphaEquation_->beginStep(convectingFlux(), deltaT);
    // A free body's pose at t + dt is predicted; the mesh goes there.
    if (body_) body_->predict(t, deltaT);
    if (grid_->moving()) moveMeshTo(t + deltaT);
    boundariesTo(t + deltaT);
}

void TwoPhaseFlow::moveMeshTo(double t) {
    // Its grid flux, gravity and gh, and so the face gravity; the velocities
    // (and the old-time levels) turned from the axes of the last placement
    // into the new ones.
    const Mat3 before = grid_->placement().state.rotation();
    grid_->placeAt(t);
    const Mat3 Q = grid_->placement().state.rotation().transpose() * before;
    momentum_->turnOldLevel(Q);
    parallel::forEach(mesh_.nCells(), [&](Index c) { U_[c] = Q * U_[c]; });
    updateRelativeFlux();
    updateProperties();
}

void TwoPhaseFlow::boundariesTo(double t) {
    const double deltaT = time_.deltaT();
    alpha_.updateBoundary(t);
    U_.updateBoundary(t);
    pRgh_.updateBoundary(t);
    momentum_->syncComponents();
    parallel::forEach(mesh_.nFaces(), [&](Index f) { pressureCoefficient_[f] = deltaT * inverseRhoFace_[f]; });
    // A closed domain pins p (not p_rgh) in pRefCell, as interFoam does.
    const double hydrostatic = pRefCell_ >= 0 ? rho_[pRefCell_] * grid_->ghCell()[pRefCell_] : 0.0;
    pressure_->setReferenceValue(pRefValue_ - parallel::valueFromOwner(mesh_, pRefCell_, hydrostatic));
}

double TwoPhaseFlow::flowPass(int pass) {
    const double dt = time_.deltaT();
    const auto t0 = Clock::now();
    // A free body: from the second pass on, a new pose from the loads of the
    // last, and the mesh placed there, before the flow.
    double poseChange = 0;
    if (body_ && body_->coupled() && pass > 0) {
        poseChange = body_->correct(*flowView_);
        moveMeshTo(time_.time() + dt);
        boundariesTo(time_.time() + dt);
    }
    bodySeconds_ += seconds(t0, Clock::now());
    std::copy(U_.values().begin(), U_.values().end(), Upass_.begin());
    const auto t1 = Clock::now();
    // The coupling iterations of a free body keep alpha's face fraction and
    // U's convection weights from their third on: the switches of the
    // bounded schemes (Gamma's, measured on the light box of
    // cases/floatingBox) would otherwise keep the flow, and the loads, in a
    // two-cycle 1e-5 to 1e-4 apart, which no relaxation of the body removes.
    const bool keep = body_ && body_->coupled() && pass >= 2;
    updateMassFlux(dt, !keep);
    momentum_->keepWeights(keep);
    pressure_->faceAcceleration(inverseRhoFace_, bodyForce_, *reconstruction_, acceleration_);
    if (viscosity_->variable()) refreshViscosity(true);  // the wall shear and nu_t of the latest U
    momentum_->transposeViscousTerm(muFace_, transpose_);
    if (zones_) zones_->update(time_.time() + dt, U_.values());
    momentum_->predict(massFlux_, muFace_, acceleration_, dt);
    const auto t2 = Clock::now();
    pressure_->correctBalanced(U_, acceleration_, pressureCoefficient_, inverseRhoFace_, bodyForce_,
                               *reconstruction_, dt, flux_);
    updateRelativeFlux();
    momentum_->zeroUnsolved(U_);
    U_.correctBoundary();
    momentum_->syncComponents();
    momentumSeconds_ += seconds(t1, t2);
    pressureSeconds_ += seconds(t2, Clock::now());
    // The outer residual: the change of U over this pass, relative to max |U|;
    // with a free body, the change of its pose (not known after the first
    // pass), as the coupling converges where the flow's own passes stall on
    // the switches of the alpha scheme at 1e-5.
    const double change = relativeVelocityChange(mesh_, U_.values(), Upass_);
    if (!body_) return change;
    const auto t3 = Clock::now();
    updateStaticPressure();
    body_->measureLoads(p_, U_, mu_, muFace_, grid_->placement());
    body_->countPass();
    bodySeconds_ += seconds(t3, Clock::now());
    if (!body_->coupled()) return change;
    return pass == 0 ? 1.0 : poseChange;
}

void TwoPhaseFlow::transport(double t, double deltaT) {
    if (body_) body_->accept(*flowView_, t + deltaT);
    const auto t0 = Clock::now();
    alphaEquation_->solve(convectingFlux(), deltaT);
    if (zones_) zones_->relaxAlpha(alpha_, t + deltaT, deltaT);
    updateProperties();
    refreshViscosity(false);
    updateStaticPressure();
    alphaSeconds_ += seconds(t0, Clock::now());
}

void TwoPhaseFlow::finishStep(double) {
    minAlpha_ = 1e300;
    maxAlpha_ = -1e300;
    std::string found;
    for (Index c = 0; c < mesh_.nOwnedCells() && found.empty(); ++c) {
        if (!std::isfinite(alpha_[c])) found = "alpha is not finite" + parallel::inCellText(mesh_, c);
        else if (!std::isfinite(pRgh_[c])) found = "p_rgh is not finite" + parallel::inCellText(mesh_, c);
        else if (!U_[c].allFinite()) found = "U is not finite" + parallel::inCellText(mesh_, c);
        // Far outside [0, 1] the transport has lost the interface: stop
        // rather than carry negative water.
        else if (alpha_[c] < -0.1 || alpha_[c] > 1.1)
            found = "alpha left [0, 1] (" + std::to_string(alpha_[c]) + ")" + parallel::inCellText(mesh_, c) +
                    ": lower time.maxInterfaceCourant";
        minAlpha_ = std::min(minAlpha_, alpha_[c]);
        maxAlpha_ = std::max(maxAlpha_, alpha_[c]);
    }
    parallel::throwIfAny<RunError>(mesh_.communicator(), found);
    minAlpha_ = mesh_.communicator().min(minAlpha_);
    maxAlpha_ = mesh_.communicator().max(maxAlpha_);
    waterVolume_ = parallel::sumOverCells(mesh_, [&](Index c) { return alpha_[c] * mesh_.geometry().V[c]; });
    fvm::netOutflow(mesh_, flux_, work_);
    continuityError_ = std::max(
        0.0, parallel::maxOverCells(mesh_, [&](Index c) { return std::abs(work_[c]) / mesh_.geometry().V[c]; }));
}

std::vector<io::CellArray> TwoPhaseFlow::fieldArrays(const std::vector<std::string>& names) {
    std::vector<io::CellArray> arrays;
    for (const auto& n : names) {
        if (n == "U") {
            // Inertial components, as the written points are placed (meshPlacement).
            const Vec3* U = U_.values().data();
            if (grid_->moving()) {
                writtenU_.resize(static_cast<std::size_t>(mesh_.nCells()));
                for (Index c = 0; c < mesh_.nCells(); ++c) writtenU_[c] = grid_->placement().toInertialVector(U_[c]);
                U = writtenU_.data();
            }
            arrays.push_back({"U", 3, std::span<const double>(U->data(), 3 * mesh_.nCells())});
        }
        if (n == "p") arrays.push_back({"p", 1, p_.values()});
        if (n == "p_rgh") arrays.push_back({"p_rgh", 1, pRgh_.values()});
        if (n == "alpha") arrays.push_back({"alpha", 1, alpha_.values()});
        if (n == "rho") arrays.push_back({"rho", 1, rho_.values()});
    }
    viscosity_->addCellArrays(names, arrays);
    return arrays;
}

std::vector<std::string> TwoPhaseFlow::historyColumns() const {
    return {"U iterations",     "U residual",  "p_rgh iterations", "p_rgh residual",   "alpha iterations",
            "alpha residual",   "continuity [1/s]", "water volume [m3]", "water volume change", "alphaMin",
            "alphaMax"};
}

std::vector<double> TwoPhaseFlow::historyRow() const {
    const auto& u = momentum_->stats();
    const auto& p = pressure_->stats();
    const double change = waterVolume0_ > 0 ? (waterVolume_ - waterVolume0_) / waterVolume0_ : 0.0;
    return {double(u.iterations),
            u.finalResidual,
            double(p.iterations),
            p.finalResidual,
            double(alphaEquation_->iterations()),
            alphaEquation_->residual(),
            continuityError_,
            waterVolume_,
            change,
            minAlpha_,
            maxAlpha_};
}

std::string TwoPhaseFlow::progress() const {
    const auto& u = momentum_->stats();
    const auto& p = pressure_->stats();
    const double change = waterVolume0_ > 0 ? (waterVolume_ - waterVolume0_) / waterVolume0_ : 0.0;
    char line[256];
    std::snprintf(line, sizeof(line), "U %d it  p_rgh %d it (%.1e)  alpha %d it  alpha [%.1e, 1%+.1e]  volume %+.1e",
                  u.iterations, p.iterations, p.finalResidual, alphaEquation_->iterations(), minAlpha_,
                  maxAlpha_ - 1.0, change);
    if (body_) return std::string(line) + "  " + body_->progress(grid_->placement());
    return line;
}

std::vector<SolverMode::History> TwoPhaseFlow::otherHistories() const {
    if (!body_) return {};
    return {{body_->name(), body_->historyColumns()}};
}

std::vector<std::vector<double>> TwoPhaseFlow::otherHistoryRows() const {
    if (!body_) return {};
    return {body_->historyRow(grid_->placement())};
}

std::string TwoPhaseFlow::summary() const {
    char line[256];
    std::snprintf(line, sizeof(line),
                  "twoPhase: %ld cells, %s (rho %g, nu %g) and %s (rho %g, nu %g), %s mixed, alpha by %s, theta %g, "
                  "%d outer correctors",
                  static_cast<long>(parallel::nGlobalCells(mesh_)), mixture_.phase1().name.c_str(), mixture_.phase1().rho,
                  mixture_.phase1().nu, mixture_.phase2().name.c_str(), mixture_.phase2().rho, mixture_.phase2().nu,
                  mixture_.mixesNu() ? "nu" : "mu", alphaScheme_.c_str(), theta_, outer_.maxPasses());
    return line;
}

std::vector<StageTime> TwoPhaseFlow::stageTimes() const {
    std::vector<StageTime> out{{"momentum", momentumSeconds_}, {"pressure", pressureSeconds_}, {"alpha", alphaSeconds_}};
    if (body_) out.push_back({"body", bodySeconds_});
    return out;
}

namespace {
const registry::Registrar<SolverMode, TwoPhaseFlow> registerTwoPhase{
    "twoPhase", "water and air with a VoF interface (CICSAM), balanced-force p_rgh (interFoam's equations)",
    TwoPhaseFlow::physicsParameters()};
}

}  // namespace numels::algorithm
