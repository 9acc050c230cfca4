// Output files that never look complete unless they are: text goes to "<name>.partial" and is
// renamed to "<name>" by commit(). A run that fails or is interrupted leaves only the clearly
// named .partial file, and a previous complete file stays untouched until the rename.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

namespace opendraw {

class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path final_path);
    // Continues the .partial a checkpointed run left (std::runtime_error if it is missing);
    // resume_at() then cuts it back to the checkpoint's length.
    struct Continue {};
    AtomicFile(std::filesystem::path final_path, Continue);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    std::FILE* stream() { return file_; }
    void write(const std::string& text);
    void commit();  // flush, close, rename over the final name
    long written();  // bytes in the .partial so far (flushed)
    void resume_at(long bytes);
    const std::filesystem::path& path() const { return final_; }

private:
    std::filesystem::path final_, partial_;
    std::FILE* file_ = nullptr;
};

// Writes a whole file atomically.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// Shortest round-trip decimal of a finite double ("%.17g" precision); throws on NaN or inf so that
// no output file ever carries one.
std::string format_number(double value);

}  // namespace opendraw
