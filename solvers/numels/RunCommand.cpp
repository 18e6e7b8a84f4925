#include "RunCommand.hpp"

#include "InputError.hpp"
#include "algorithm/Case.hpp"
#include "algorithm/StopRequest.hpp"
#include "algorithm/TimeLoop.hpp"
#include "Help.hpp"
#include "ModeSections.hpp"
#include "io/Log.hpp"
#include "mesh/MeshQuality.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/DecompositionReport.hpp"
#include "parallel/RunMeshes.hpp"
#include "parallel/Threads.hpp"

#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>

namespace numels::cli {

namespace {


}  // namespace

std::unique_ptr<mesh::PolyMesh> checkedMesh(const algorithm::Case& c, bool print) {
    checkBeforeMesh(c);  // a typo must not wait for a large mesh
    auto mesh = c.buildMesh();
    const auto report = mesh::checkQuality(*mesh);
    if (print) mesh::printQuality(report, std::cout);
    if (!report.errors.empty()) {
        std::string all;
        for (const auto& e : report.errors) all += "\n  " + e;
        throw InputError("mesh of " + c.dir().string() + " is not usable:" + all);
    }
    return mesh;
}

int checkCommand(const CaseArguments& args, registry::PluginLoader& loader) {
    const algorithm::Case c(args.casePath, args.overrides, loader);
    const auto mesh = checkedMesh(c, true);
    const auto decomposition = parallel::makeDecomposition(c.dict());
    if (args.ranks > 0)
        parallel::reportDecomposition(*mesh, *decomposition, parallel::decompositionName(c.dict()), args.ranks,
                                      std::cout);
    io::Log log;
    log.setQuiet(true);
    const algorithm::TimeLoop loop(c, *mesh, c.dir() / "output", log);
    std::cout << "Case OK: every name and key checked; nothing solved.\n";
    return 0;
}

int runCommand(const CaseArguments& args, registry::PluginLoader& loader) {
    // Started by mpirun: one rank of a distributed run; else one process and no MPI at all.
    const parallel::Communicator& comm = parallel::launchedByMpi() ? parallel::world() : parallel::serial();
    parallel::setThreadCount(args.threads);
    const algorithm::Case c(args.casePath, args.overrides, loader);
    const auto meshes = parallel::distributeMesh(checkedMesh(c, false), c.dict(), comm);
    io::Log log;
    algorithm::TimeLoop loop(c, meshes.solved(), c.dir() / "output", log, args.restart, std::nullopt,
                             meshes.written());
    algorithm::installStopHandlers();
    // The log's header: what ran, on what, when.
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
    std::string version = versionText();
    if (!version.empty() && version.back() == '\n') version.pop_back();
    std::vector<std::string> header{version, "command: " + args.commandLine,
                                    "case: " + std::filesystem::absolute(c.dir()).string(), std::string("date: ") + date,
                                    "threads: " + std::to_string(parallel::threadCount())};
    if (comm.parallel())
        header.push_back("MPI ranks: " + std::to_string(comm.size()) + ", decomposition " +
                         parallel::decompositionName(c.dict()));
    if (parallel::threadCount() > 1) {
        const char* policy = std::getenv("OMP_WAIT_POLICY");
        header.push_back(std::string("OMP_WAIT_POLICY: ") + (policy ? policy : "(OpenMP's default)"));
    }
    try {
        loop.run(header);
    } catch (const algorithm::StopRequested&) {
        throw;  // the time loop logged it
    } catch (const RunError&) {
        throw;  // likewise
    } catch (const std::exception& e) {
        log.record(std::string("numels: ") + e.what());
        throw;
    }
    return 0;
}

}  // namespace numels::cli
