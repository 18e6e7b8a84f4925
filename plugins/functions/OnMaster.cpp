#include "OnMaster.hpp"

#include "InputError.hpp"

#include <cstdint>
#include <exception>
#include <string>

namespace numels::functions {

namespace {

// Rank 0's `text` on every rank.
std::string broadcastText(const parallel::Communicator& comm, std::string text) {
    std::int64_t size = static_cast<std::int64_t>(text.size());
    comm.broadcast(std::as_writable_bytes(std::span(&size, 1)), 0);
    text.resize(static_cast<std::size_t>(size));
    if (size > 0) comm.broadcast(std::as_writable_bytes(std::span(text.data(), text.size())), 0);
    return text;
}

}  // namespace

void onMaster(const parallel::Communicator& comm, const std::function<void()>& work) {
    if (!comm.parallel()) {
        work();
        return;
    }
    enum : int { none = 0, input = 1, other = 2 };
    std::exception_ptr failure;
    std::string message;
    int kind = none;
    if (comm.master()) {
        try {
            work();
        } catch (const InputError& e) {
            failure = std::current_exception();
            message = e.what();
            kind = input;
        } catch (const std::exception& e) {
            failure = std::current_exception();
            message = e.what();
            kind = other;
        } catch (...) {
            failure = std::current_exception();
            message = "an unknown error on rank 0";
            kind = other;
        }
    }
    kind = static_cast<int>(comm.max(static_cast<double>(kind)));
    if (kind == none) return;
    message = broadcastText(comm, message);
    if (failure) std::rethrow_exception(failure);
    if (kind == input) throw InputError(message);
    throw RunError(message);
}

}  // namespace numels::functions
