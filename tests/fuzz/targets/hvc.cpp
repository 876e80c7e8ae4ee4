// A Hopsan validation file (.hvc): the model it names and the variables with their reference
// files and columns. (The reference data themselves go through the csv target's reader.)
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "hmf/Validation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = koppla::fuzz::writeInput(data, size, "case.hvc");
    try {
        (void)koppla::hmf::readValidation(path);
    } catch (const koppla::Error&) {
    }
    return 0;
}
