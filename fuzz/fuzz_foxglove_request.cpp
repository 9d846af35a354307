// A client's text message to the Foxglove live view (foxglove/, DecodeClientRequest): the one
// parser of dynobs that reads from the network. On any bytes it returns a request, kInvalid with
// the reason for what is not one; nothing escapes, not even the project's own errors.
#include <string>

#include "dynobs_foxglove/protocol.hpp"
#include "fuzz_parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const dynobs::foxglove::ClientRequest request = dynobs::foxglove::DecodeClientRequest(text);
    if (request.kind == dynobs::foxglove::ClientRequest::Kind::kInvalid && request.error.empty())
        __builtin_trap();  // an invalid request always says why
    return 0;
}
