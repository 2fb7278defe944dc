#pragma once
// SHA-256 (FIPS 180-4) and the digest trailer of tandem's binary files (checkpoints .pt, frozen actors .mlp): a
// file is its payload followed by "tandem-sha256:" + the payload's SHA-256 in 64 lower-case hex digits + "\n".
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace tandem {

/// A SHA-256 digest, 32 bytes.
using Sha256Digest = std::array<std::uint8_t, 32>;

/// The SHA-256 of `bytes`.
Sha256Digest sha256(std::string_view bytes);
/// `d` as 64 lower-case hex digits.
std::string to_hex(const Sha256Digest& d);

/// The size of the digest trailer [bytes].
inline constexpr std::size_t kDigestTrailerSize = 14 + 64 + 1;

/// `payload` followed by its digest trailer.
std::string with_digest_trailer(std::string payload);
/// The payload of `bytes` when they end in a digest trailer whose digest is the payload's; nullopt when they end in
/// none. A digest that differs is a UserError "<what> is corrupted: payload digest <ours> does not match the
/// recorded <trailer's>".
std::optional<std::string_view> verified_payload(std::string_view bytes, const std::string& what);

}  // namespace tandem
