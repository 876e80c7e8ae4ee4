// A parameter expression of a Hopsan model (hmf/Expression.hpp), with three names defined.
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "hmf/Expression.hpp"

#include <optional>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto lookup = [](std::string_view name) -> std::optional<double> {
        if (name == "p_s") return 15e6;
        if (name == "A") return 1e-3;
        if (name == "self.Kc#Value") return 0.0;
        return std::nullopt;
    };
    try {
        (void)koppla::hmf::evaluate(koppla::fuzz::text(data, size), lookup, "fuzz");
    } catch (const koppla::Error&) {
    }
    return 0;
}
