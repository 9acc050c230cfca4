// Shared by the fuzz targets: the loaders read paths, so each input goes to a file of this
// process's own first (in /dev/shm where it exists: no disk traffic per execution).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace opendraw::fuzz {

inline std::string input_path(const char* suffix) {
    const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    return (dir / ("opendraw_fuzz_" + std::to_string(::getpid()) + suffix)).string();
}

inline void write_input(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
}

}  // namespace opendraw::fuzz
