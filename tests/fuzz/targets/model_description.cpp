// An FMU's modelDescription.xml: parsed as the importer parses it, then every rule checked.
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "fmi/ModelDescription.hpp"
#include "fmi/ModelDescriptionRules.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const koppla::fmi::ModelDescription md = koppla::fmi::parseModelDescription(
            koppla::fuzz::text(data, size), "modelDescription.xml");
        (void)koppla::fmi::checkModelDescription(md);
    } catch (const koppla::Error&) {
    }
    return 0;
}
