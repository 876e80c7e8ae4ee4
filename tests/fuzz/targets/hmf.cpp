// A Hopsan model file (.hmf) with its parameter expressions: loaded as `koppla system run` loads
// it (the default component library), then compiled into a simulation (connections, node types,
// the log plan), which checks the model as a whole.
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "hmf/ModelFile.hpp"
#include "tlm/Simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = koppla::fuzz::writeInput(data, size, "model.hmf");
    try {
        koppla::hmf::ModelFile model = koppla::hmf::loadModel(path);
        koppla::tlm::Simulation simulation(*model.system, model.settings);
    } catch (const koppla::Error&) {
    }
    return 0;
}
