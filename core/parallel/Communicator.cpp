#include "parallel/Communicator.hpp"

#include "InputError.hpp"
#include "parallel/SerialCommunicator.hpp"
#include "registry/RegistryImpl.hpp"

#include <cstdlib>
#include <memory>

template class numels::registry::Registry<numels::parallel::Communicator>;

namespace numels::parallel {

double Communicator::sum(double value) const {
    sum(std::span<double>(&value, 1));
    return value;
}

std::int64_t Communicator::sum(std::int64_t value) const {
    sum(std::span<std::int64_t>(&value, 1));
    return value;
}

double Communicator::max(double value) const {
    max(std::span<double>(&value, 1));
    return value;
}

double Communicator::min(double value) const {
    min(std::span<double>(&value, 1));
    return value;
}

bool Communicator::any(bool value) const { return max(value ? 1.0 : 0.0) > 0.5; }

bool launchedByMpi() {
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(name) != nullptr) return true;
    return false;
}

const Communicator& serial() {
    static const SerialCommunicator one;
    return one;
}

const Communicator& world() {
    static const std::unique_ptr<Communicator> made = [] {
        std::unique_ptr<Communicator> c;
        if (!launchedByMpi()) return c;
        auto& registry = registry::Registry<Communicator>::instance();
        if (!registry.has("mpi"))
            throw RunError("numels was started by an MPI launcher, but the mpi communicator plugin "
                           "(libnumels_communicator.so) is not loaded; build numels with MPI (etc/setup.sh installs it)");
        return registry.create(CommunicatorContext{}, Dict::fromJson("mpi", "(MPI launch)"));
    }();
    return made ? *made : serial();
}

}  // namespace numels::parallel
