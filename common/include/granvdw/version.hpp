#pragma once
namespace granvdw {
inline constexpr const char* kVersion = GRANVDW_VERSION;
}
