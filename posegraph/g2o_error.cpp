#include "posegraph/g2o_error.hpp"

namespace topomap::posegraph {

G2oError::G2oError(const std::string& file, const std::string& message)
    : std::runtime_error(file + ": " + message), file_(file) {}

G2oError::G2oError(const std::string& file, std::size_t line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message), file_(file), line_(line) {}

G2oError::G2oError(const std::string& file, const std::runtime_error& cause)
    : std::runtime_error(cause.what()), file_(file) {}

}  // namespace topomap::posegraph
