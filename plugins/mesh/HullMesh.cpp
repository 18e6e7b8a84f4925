#include "HullMesh.hpp"

#include "BlockAssembly.hpp"
#include "HullGridLayout.hpp"
#include "InputError.hpp"
#include "MirroredBlock.hpp"
#include "PointBlock.hpp"
#include "TransomBlock.hpp"
#include "mesh/MeshQuality.hpp"
#include "registry/Registrar.hpp"

#include <cmath>
#include <sstream>

namespace numels::mesh {

namespace {

// The sides of the swept block (StructuredBlock's order).
constexpr int aft = 0, fore = 1, contourSide = 2, outerSide = 3, bottomSide = 4, topSide = 5;

std::string metres(double v) {
    std::ostringstream s;
    s << v << " m";
    return s.str();
}

// Unit normal (y, z) of the section contour at contour node k, out of the hull.
Eigen::Vector2d contourNormal(const HullForm& form, double x, const std::vector<double>& s, std::size_t k) {
    const double h = 1e-6 * form.length();
    const double up = k + 1 < s.size() ? std::min(s[k] + h, s[k + 1]) : s[k];
    const double down = k > 0 ? std::max(s[k] - h, s[k - 1]) : s[k];
    const Eigen::Vector2d t = form.section(x, up) - form.section(x, down);
    return Eigen::Vector2d(t.y(), -t.x()).normalized();
}

// The inner nodes of a section (symmetry plane under the keel, then the
// contour) and the directions their lines leave in: normal to the hull,
// smoothed where the keel turns the inner boundary, so that neighbours do
// not cross. From the band's lower edge up they are horizontal, so the
// layers are flat out to the wall (still water is then in equilibrium,
// and the interface crosses no bent cells); the wall's flare in the band
// is the non-orthogonality the hull's first cells there take.
struct SectionStart {
    std::vector<Eigen::Vector2d> node, direction;
};

// Tuned on the Wigley hull's H-grid (non-orthogonality 45 degrees at most,
// where 3 passes and no keel slope gave 65; bends of 4 spacings gave 51,
// of 8 crossed lines) and the barge's C-grid (48 at refinement 1 and 61 at
// 2 with bends of 8 spacings, 64 with 2): the directions smoothed in 8
// passes, and the H-grid's line from the keel aimed at 0.7 of the angle of
// the hull's normal below the horizontal.
constexpr int normalSmoothingPasses = 8;
double bendGaps(SectionGrid grid) { return grid == SectionGrid::hGrid ? 2.0 : 8.0; }
constexpr double keelSlopeShare = 0.7;

SectionStart sectionStart(const HullForm& form, const HullGridLayout& layout, double x) {
    const Index nk = layout.nInner(), keel = layout.keelNode();
    SectionStart start;
    start.node.resize(nk + 1);
    start.direction.resize(nk + 1);
    const Eigen::Vector2d keelPoint = form.section(x, layout.s.front());
    for (Index k = 0; k < keel; ++k) {
        start.node[k] = {0.0, layout.zBottom + layout.belowKeel[k] * (keelPoint.y() - layout.zBottom)};
        start.direction[k] = {1.0, 0.0};
    }
    for (Index k = keel; k <= nk; ++k) {
        start.node[k] = form.section(x, layout.s[k - keel]);
        start.direction[k] = k - keel < layout.bandFrom ? contourNormal(form, x, layout.s, k - keel)
                                                        : Eigen::Vector2d(1.0, 0.0);
    }
    // A C-grid's first line runs down the symmetry plane from the keel.
    if (layout.grid == SectionGrid::cGrid) start.direction[0] = {0.0, -1.0};
    for (int pass = 0; pass < normalSmoothingPasses; ++pass) {
        std::vector<Eigen::Vector2d> smoothed = start.direction;
        for (Index k = 1; k < keel + layout.bandFrom; ++k)
            smoothed[k] = (start.direction[k - 1] + 2 * start.direction[k] + start.direction[k + 1]).normalized();
        start.direction = smoothed;
    }
    return start;
}

}  // namespace

ParamSpec HullMesh::parameters() {
    ParamSpec spec;
    spec.required("hull", ParamType::object, "",
                  "the hull: {\"name\": \"hull\", \"form\": {\"type\": \"wigley\", ...}} (numels list hullForm)")
        .optional("domain", ParamType::object, nlohmann::json::object(), "hull lengths",
                  "extent from the hull: {\"ahead\": 1, \"behind\": 2, \"side\": 1, \"depth\": 1, \"air\": 0.15}")
        .optional("cellsAlongHull", ParamType::integer, 40, "", "cells from stern to bow (half as long at the ends)")
        .optional("bandHeight", ParamType::number, "m",
                  "half-height of the band of horizontal layers about the waterline (default 0.02 length): "
                  "wide enough for the crests, sinkage and trim")
        .optional("bandCells", ParamType::integer, 12, "", "cells across the band's height")
        .optional("firstCellHeight", ParamType::number, "m",
                  "wall-normal height of the first cell at the waterline amidships (default 0.001 length); "
                  "refinement leaves it as it is")
        .optional("growth", ParamType::number, 1.2, "",
                  "largest ratio of neighbouring cell sizes (a refinement r > 1 takes its r-th root)")
        .optional("nearCellSize", ParamType::number, "m",
                  "cell size out from the hull within refinedWidth (default length / cellsAlongHull)")
        .optional("refinedWidth", ParamType::number, 0.25, "hull lengths", "width beside the hull held at nearCellSize")
        .optional("farCellSize", ParamType::number, 0.1, "hull lengths", "largest cell size towards the far field")
        .optional("refinement", ParamType::number, 1.0, "",
                  "factor on every cell count (2: twice as fine in each direction), the first cell excepted; "
                  "cases/wigley has 22 600 cells at 0.35 and 95 900 at 1, the reference paper's half-domain size")
        .optional("halfDomain", ParamType::boolean, true, "",
                  "the half y >= 0 with a symmetry plane at y = 0 (false: the full domain, twice the cells, for "
                  "heel, sway, yaw and manoeuvres)")
        .optional("maxNonOrthogonality", ParamType::number, 65.0, "degree",
                  "the grid is refused past this (the Wigley hull's grids reach 45)");
    return spec;
}

HullMesh::HullMesh(const MeshSourceContext&, const Dict& dict) : where_(dict.where()) {
    ParamSpec hullSpec;
    hullSpec.optional("name", ParamType::string, "hull", "",
                      "the hull's patch; a form with a chine or bilge has NAMEBottom and NAMESide, and transoms NAMETransom")
        .required("form", ParamType::object, "", "the hull form: {\"type\": \"wigley\", ...}");
    const Dict hull = dict.sub("hull").validated(hullSpec, "the hull");
    hullPatch_ = hull.get<std::string>("name");
    form_ = registry::Registry<HullForm>::instance().create({}, hull.sub("form"));
    const double L = form_->length();

    ParamSpec domainSpec;
    domainSpec.optional("ahead", ParamType::number, 1.0, "hull lengths", "inlet ahead of the bow")
        .optional("behind", ParamType::number, 2.0, "hull lengths", "outlet behind the stern")
        .optional("side", ParamType::number, 1.0, "hull lengths", "side from the centre plane")
        .optional("depth", ParamType::number, 1.0, "hull lengths", "bottom below the waterline")
        .optional("air", ParamType::number, 0.15, "hull lengths", "top above the waterline");
    const Dict domain = dict.sub("domain").validated(domainSpec, "the domain");
    for (const char* key : {"ahead", "behind", "side", "depth", "air"})
        if (!(domain.get<double>(key) > 0))
            domain.fail("expected a positive number of hull lengths, found " + Dict::show(domain.json().at(key)), key);
    ahead_ = domain.get<double>("ahead");
    behind_ = domain.get<double>("behind");
    side_ = domain.get<double>("side");
    depth_ = domain.get<double>("depth");
    air_ = domain.get<double>("air");

    refinement_ = dict.get<double>("refinement");
    if (!(refinement_ > 0)) dict.fail("expected a positive factor, found " + Dict::show(dict.json().at("refinement")), "refinement");
    auto count = [&](const char* key) {
        const int n = dict.get<int>(key);
        if (n < 2) dict.fail("expected at least 2 cells, found " + std::to_string(n), key);
        return static_cast<Index>(std::max(2L, std::lround(n * refinement_)));
    };
    cellsAlongHull_ = count("cellsAlongHull");
    bandCells_ = count("bandCells");
    auto positive = [&](const char* key, double byDefault) {
        const double v = dict.has(key) ? dict.get<double>(key) : byDefault;
        if (!(v > 0)) dict.fail("expected a positive number, found " + Dict::show(dict.json().at(key)), key);
        return v;
    };
    bandHeight_ = positive("bandHeight", 0.02 * L);
    firstCellHeight_ = positive("firstCellHeight", 0.001 * L);
    nearCellSize_ = positive("nearCellSize", L / dict.get<int>("cellsAlongHull")) / refinement_;
    refinedWidth_ = positive("refinedWidth", 0.25);
    farCellSize_ = positive("farCellSize", 0.1) * L / refinement_;
    growth_ = dict.get<double>("growth");
    if (!(growth_ > 1.0 && growth_ <= 2.0))
        dict.fail("expected a ratio above 1 and at most 2, found " + Dict::show(dict.json().at("growth")), "growth");
    maxNonOrthogonality_ = dict.get<double>("maxNonOrthogonality");
    halfDomain_ = dict.get<bool>("halfDomain");

    // The hull must fit, and the layers must fit where they go.
    const double T = form_->draft(), halfBeam = 0.5 * form_->beam();
    if (bandHeight_ >= T)
        dict.fail("the band (±" + metres(bandHeight_) + " about the waterline) reaches the keel (draft " + metres(T) +
                      "); the grid's layers must end above it: lower bandHeight",
                  "bandHeight");
    if (air_ * L <= bandHeight_)
        domain.fail("the domain top (" + metres(air_ * L) + " above the waterline) is inside the band (±" +
                        metres(bandHeight_) + "): raise air or lower bandHeight",
                    "air");
    if (air_ * L > form_->freeboard())
        domain.fail("the domain top (" + metres(air_ * L) + " above the waterline) is above the deck (" +
                        metres(form_->freeboard()) + "); the hull's sides must run through the top: lower air",
                    "air");
    if (form_->flatBottom()) {
        // A C-grid's layers need the hull's side through the band (s = z there).
        const Eigen::Vector2d edge = form_->section(0.0, -bandHeight_);
        if (std::abs(edge.y() + bandHeight_) > 1e-9 * L)
            dict.fail("the band's lower edge (" + metres(-bandHeight_) + ") is below the hull's side (in its bilge "
                          "or below its chine); lower bandHeight",
                      "bandHeight");
    }
    if (depth_ * L <= 1.25 * T)
        domain.fail("the bottom (" + metres(depth_ * L) + " below the waterline) leaves no room under the keel (draft " +
                        metres(T) + "); the hull does not fit in the domain: raise depth",
                    "depth");
    if (side_ * L <= halfBeam + refinedWidth_ * L)
        domain.fail("the side (" + metres(side_ * L) + " from the centre plane) is inside the half-beam plus the refined "
                        "width (" + metres(halfBeam + refinedWidth_ * L) + "); the hull does not fit: raise side or "
                        "lower refinedWidth",
                    "side");
    const double bandCell = 2 * bandHeight_ / double(bandCells_);
    if (firstCellHeight_ >= bandCell || firstCellHeight_ >= nearCellSize_)
        dict.fail("the first cell (" + metres(firstCellHeight_) + " from the wall) is larger than the band's cells it "
                      "sits in (" + metres(bandCell) + " high, " + metres(nearCellSize_) + " out from the hull); "
                      "lower firstCellHeight or use fewer bandCells",
                  "firstCellHeight");
}

std::unique_ptr<PolyMesh> HullMesh::build() const {
    const double L = form_->length();
    HullGridSizes sizes;
    sizes.length = L;
    sizes.draft = form_->draft();
    sizes.halfBeam = 0.5 * form_->beam();
    sizes.ahead = ahead_ * L;
    sizes.behind = behind_ * L;
    sizes.side = side_ * L;
    sizes.depth = depth_ * L;
    sizes.air = air_ * L;
    sizes.cellsAlongHull = cellsAlongHull_;
    sizes.bandHeight = bandHeight_;
    sizes.bandCells = bandCells_;
    sizes.firstCellHeight = firstCellHeight_;
    // A finer grid also grows more gently, so that it refines everywhere alike
    // (the count of graded cells would else rise only with the logarithm).
    sizes.growth = std::pow(growth_, 1.0 / std::max(refinement_, 1.0));
    sizes.nearCellSize = nearCellSize_;
    sizes.refinedWidth = refinedWidth_ * L;
    sizes.farCellSize = farCellSize_;
    // The line from the keel descends towards the hull's normal there amidships.
    const Eigen::Vector2d keelNormal = contourNormal(*form_, 0.0, {form_->keelCoordinate(), 0.0}, 0);
    sizes.keelSlope = std::tan(keelSlopeShare * std::atan2(-keelNormal.y(), keelNormal.x()));
    // One cell between knuckles (a bilge's two halves as two chords) however
    // fine the grid: finer, the corner of the block behind a transom lies on
    // the arc, nearly straight, and its cells pass 60 degrees (70 at
    // refinement 1 with 4 cells a half).
    sizes.cellsBetweenKnuckles = 1;
    sizes.grid = form_->flatBottom() ? SectionGrid::cGrid : SectionGrid::hGrid;
    const HullGridLayout layout(sizes, form_->keelCoordinate(), form_->knuckles());

    const Index ni = static_cast<Index>(layout.x.size()) - 1, nj = static_cast<Index>(layout.eta.size()) - 1,
                nk = layout.nInner();
    PointBlock block({ni, nj, nk}, where_ + " (the hull mesher's grid)");
    for (Index i = 0; i <= ni; ++i) {
        const double x = layout.x[i];
        const SectionStart start = sectionStart(*form_, layout, x);
        for (Index k = 0; k <= nk; ++k) {
            // The line leaves its node along the start direction and bends to
            // its node on the side within a few spacings of the neighbours,
            // so its sideways excursion stays within half of one.
            const Eigen::Vector2d c = start.node[k], o = layout.outer[k], d = start.direction[k];
            const double span = (o - c).norm();
            const double gap = std::min(k > 0 ? (c - start.node[k - 1]).norm() : span,
                                        k < nk ? (start.node[k + 1] - c).norm() : span);
            const double turn = std::abs(d.x() * (o - c).y() - d.y() * (o - c).x()) / span;  // sine of the angle
            const double bend = std::min(span, bendGaps(layout.grid) * gap / std::max(turn, 1e-6));
            for (Index j = 0; j <= nj; ++j) {
                const double e = layout.eta[j];
                const double b = std::min(1.0, e * span / bend);  // 0 .. 1 over the bend length
                const double bump = b * (1 - b) * (1 - b);          // slope 1 at the wall, 0 from the bend on
                const Eigen::Vector2d p = c + (o - c) * e + bend * (d - (o - c) / span) * bump;
                block.at(i, j, k) = Vec3(x, p.x(), p.y());
            }
        }
    }
    // Beyond a transom the contour's faces meet the block that fills the
    // section there; beyond a pointed end they lie on the centre plane: the
    // symmetry patch of a half domain, joined to the mirror image in a full one.
    const std::string centrePlane = halfDomain_ ? "symmetry" : "";
    // The hull's parts: a form with a chine or bilge above its keel has a
    // bottom and a side, and each transom is a part of its own.
    const bool twoParts = form_->chineCoordinate() > form_->keelCoordinate();
    const bool transoms = form_->transomStern() || form_->transomBow();
    const std::string bottomPatch = twoParts ? hullPatch_ + "Bottom" : hullPatch_;
    const std::string sidePatch = twoParts || transoms ? hullPatch_ + "Side" : hullPatch_;
    const std::string transomPatch = hullPatch_ + "Transom";
    Index bottomNodes = 0;
    while (twoParts && bottomNodes < static_cast<Index>(layout.s.size()) - 1 &&
           layout.s[bottomNodes] < form_->chineCoordinate() - 1e-12 * form_->length())
        ++bottomNodes;
    const Index keel = layout.keelNode();
    for (Index k = 0; k < nk; ++k)
        for (Index i = 0; i < ni; ++i) {
            const Index f = i + ni * k;
            const bool aftOfStern = i < layout.sternStation, foreOfBow = i >= layout.bowStation;
            std::string inner = k >= keel ? (k - keel < bottomNodes ? bottomPatch : sidePatch) : centrePlane;
            if (aftOfStern || foreOfBow)
                inner = (aftOfStern ? form_->transomStern() : form_->transomBow()) && k >= keel ? "" : centrePlane;
            block.setFacePatch(contourSide, f, inner);
            block.setFacePatch(outerSide, f, k < layout.bottomFaces ? "bottom" : "side");
        }
    const std::string underKeel = layout.grid == SectionGrid::hGrid ? "bottom" : centrePlane;
    for (Index f = 0; f < block.nSideFaces(bottomSide); ++f) block.setFacePatch(bottomSide, f, underKeel);
    for (Index f = 0; f < block.nSideFaces(topSide); ++f) block.setFacePatch(topSide, f, "top");
    for (Index f = 0; f < block.nSideFaces(aft); ++f) block.setFacePatch(aft, f, "outlet");
    for (Index f = 0; f < block.nSideFaces(fore); ++f) block.setFacePatch(fore, f, "inlet");

    std::vector<const StructuredBlock*> blocks{&block};
    std::vector<PointBlock> transomBlocks;
    transomBlocks.reserve(2);
    if (form_->transomStern())
        transomBlocks.push_back(transomBlock(*form_, layout, 0, layout.sternStation, layout.sternStation, transomPatch,
                                        "outlet", centrePlane, where_ + " (the block behind the stern's transom)"));
    if (form_->transomBow())
        transomBlocks.push_back(transomBlock(*form_, layout, layout.bowStation, ni, layout.bowStation, transomPatch,
                                        "inlet", centrePlane, where_ + " (the block ahead of the bow's transom)"));
    for (const auto& t : transomBlocks) blocks.push_back(&t);
    // A full domain: the half and its mirror image.
    std::vector<MirroredBlock> images;
    if (!halfDomain_) {
        images.reserve(blocks.size());
        for (const StructuredBlock* b : std::vector<const StructuredBlock*>(blocks)) images.emplace_back(*b);
        for (const auto& m : images) blocks.push_back(&m);
    }

    std::vector<std::pair<std::string, PatchType>> patches;
    for (const std::string& part : {bottomPatch, sidePatch}) {
        const bool listed = !patches.empty() && patches.back().first == part;
        if (!listed) patches.emplace_back(part, PatchType::wall);
    }
    if (transoms) patches.emplace_back(transomPatch, PatchType::wall);
    for (const char* outer : {"inlet", "outlet", "side", "bottom", "top"}) patches.emplace_back(outer, PatchType::patch);
    if (halfDomain_) patches.emplace_back("symmetry", PatchType::symmetry);
    auto mesh = assembleBlocks(blocks, patches);

    const QualityReport quality = checkQuality(*mesh);
    if (!quality.errors.empty() || quality.maxNonOrthogonality > maxNonOrthogonality_) {
        const Vec3 worst = mesh->geometry().Cf[quality.nonOrthogonalFace];
        std::ostringstream message;
        message << where_ << ": the hull grid (" << mesh->nCells() << " cells) fails its quality limits: "
                << "non-orthogonality up to " << quality.maxNonOrthogonality << " degrees (limit "
                << maxNonOrthogonality_ << ") at (" << worst.x() << ", " << worst.y() << ", " << worst.z() << ")";
        if (!quality.errors.empty()) message << "; " << quality.errors.front();
        message << "\n  lower growth, raise cellsAlongHull or bandCells, or move the domain's side and bottom out";
        throw InputError(message.str());
    }
    return mesh;
}

namespace {
const registry::Registrar<MeshSource, HullMesh> registerHull{
    "hull", "boundary-fitted hexahedral grid around a hull (half domain, symmetry plane y = 0)", HullMesh::parameters()};
}

}  // namespace numels::mesh
