// numels: the command line (DESIGN.md §6). Reads the arguments, loads the
// plugins and hands the case to the commands; no physics here.
#include "Commands.hpp"

#include "InputError.hpp"
#include "algorithm/StopRequest.hpp"

#include <iostream>

int main(int argc, char** argv) {
    try {
        return numels::cli::dispatch(argc, argv);
    } catch (const numels::algorithm::StopRequested& e) {
        std::cerr << "numels: run stopped by " << e.what() << '\n';
        return 128 + e.signal();
    } catch (const numels::InputError& e) {
        std::cerr << "numels: " << e.what() << '\n';
        return 2;
    } catch (const numels::RunError& e) {
        std::cerr << "numels: run stopped: " << e.what() << '\n';
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "numels: internal error: " << e.what() << '\n';
        return 4;
    }
}
