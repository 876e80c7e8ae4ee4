// A results CSV, as `koppla analyze`, `report` and `system validate` (Hopsan's reference data)
// read it: koppla's own layout or Hopsan's.
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        (void)koppla::parseCsv(koppla::fuzz::text(data, size), "results.csv");
    } catch (const koppla::Error&) {
    }
    return 0;
}
