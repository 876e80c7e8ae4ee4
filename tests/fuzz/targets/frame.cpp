// A frame of the coupling protocol as the receiver decodes it (docs/theory/cosim.md): the
// 12-byte header, then its payload, into a message and into the preallocated STEP and RESULT.
#include "FuzzInput.hpp"

#include "core/Error.hpp"
#include "link/Frame.hpp"

#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace link = koppla::link;
    if (size < link::kHeaderSize) return 0;
    try {
        link::FrameHeader h =
            link::decodeHeader(std::span<const std::uint8_t, link::kHeaderSize>(data, link::kHeaderSize));
        // The receiver hands over exactly h.length bytes: here, whatever follows the header.
        if (size - link::kHeaderSize > link::kMaxPayload) return 0;
        h.length = std::uint32_t(size - link::kHeaderSize);
        const std::span<const std::uint8_t> payload(data + link::kHeaderSize, h.length);
        (void)link::decodePayload(h, payload);
        if (h.type == std::uint16_t(link::MessageType::Step)) {
            link::Step step;
            link::decodePayload(h, payload, step);
        } else if (h.type == std::uint16_t(link::MessageType::Result)) {
            link::Result result;
            link::decodePayload(h, payload, result);
        }
    } catch (const koppla::Error&) {
    }
    return 0;
}
