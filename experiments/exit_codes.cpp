// The mapping from an exception's kind to the program's exit code: the one place it is decided.
#include "experiments/exit_codes.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <new>

#include "fitting/core/errors.hpp"

namespace chaserig::experiments {

Failure failure_for(std::exception_ptr error) {
  // Most specific first: CommandFailed and the named kinds derive from std::runtime_error.
  try {
    std::rethrow_exception(error);
  } catch (const CommandFailed& e) {
    return {e.exit_code(), e.what()};
  } catch (const CLI::ParseError& e) {
    return {kExitUsage, std::string(e.what()) + " (see chaserig --help)"};
  } catch (const InputError& e) {
    return {kExitInput, e.what()};
  } catch (const OutputError& e) {
    return {kExitOutput, e.what()};
  } catch (const DeviceError& e) {
    return {kExitDevice, e.what()};
  } catch (const std::filesystem::filesystem_error& e) {
    return {kExitOutput, e.what()};
  } catch (const std::invalid_argument& e) {
    return {kExitInput, e.what()};
  } catch (const std::out_of_range& e) {
    return {kExitInput, e.what()};
  } catch (const std::bad_alloc&) {
    return {kExitInternal,
            "out of memory (not a problem with the input: free memory, or record or fit a "
            "shorter session)"};
  } catch (const std::runtime_error& e) {
    // Not yet named: the parsers in acquisition/ and calibration/ still throw plain
    // runtime_errors for malformed files. Until they throw InputError, this keeps their exit 3.
    return {kExitInput, e.what()};
  } catch (const std::exception& e) {
    return {kExitInternal, std::string("internal error: ") + e.what()};
  } catch (...) {
    return {kExitInternal, "internal error: an exception of unknown type"};
  }
}

}  // namespace chaserig::experiments
