// An LS-DYNA keyword deck with the co-simulation's *COSIM_ cards: read as `koppla fe check` reads
// it (the geometry checked, the model checked: masses, areas, the critical step) and as
// `koppla cosim` reads its configuration.
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "cosim/config/CosimConfig.hpp"
#include "dyna/DeckReader.hpp"
#include "fe/output/ModelCheck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = koppla::fuzz::writeInput(data, size, "deck.k");
    try {
        koppla::dyna::ReadOptions o;
        o.checkGeometry = true;
        const koppla::dyna::DeckResult deck = koppla::dyna::readDeck(path, o);
        (void)koppla::fe::checkModel(deck.model);
    } catch (const koppla::Error&) {
    }
    try {
        (void)koppla::cosim::readCosimConfig(path);
    } catch (const koppla::Error&) {
    }
    return 0;
}
