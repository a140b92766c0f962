// Positions in input files and the two kinds of failure the program reports: bad input (the
// user can fix the file or the flags) and runtime failures (the machine could not do it).
// Library code throws these; only main() turns them into messages and exit codes.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace strahl {

/// A file's name as positions hold it: each distinct name is stored once for the whole process
/// and never freed, so a position (every token and primitive has one) is copied without copying
/// the name, and two names compare by address.
class FileName {
public:
    FileName() : name_(&kNoName) {}
    FileName(std::string_view name);  // NOLINT(google-explicit-constructor): names convert freely
    FileName(const std::string& name) : FileName(std::string_view(name)) {}
    FileName(const char* name) : FileName(std::string_view(name)) {}

    const std::string& str() const { return *name_; }
    operator const std::string&() const { return *name_; }  // NOLINT(google-explicit-constructor)
    bool empty() const { return name_->empty(); }

    friend bool operator==(const FileName& a, const FileName& b) { return a.name_ == b.name_; }

private:
    static const std::string kNoName;
    const std::string* name_;
};

/// A position in a source file, 1-based line and column (column counts bytes).
struct SourceLoc {
    FileName file;
    int line = 0;
    int col = 0;

    bool valid() const { return line > 0; }
};

/// "file:line:col" (or just "file" when there is no position), as GCC prints it.
std::string to_string(const SourceLoc& loc);
/// "line:col", for pointing at an earlier place in the same file.
std::string line_col(const SourceLoc& loc);

/// Bad input: a scene file, a mesh, a flag value. Exit code 2.
class InputError : public std::runtime_error {
public:
    InputError(SourceLoc loc, const std::string& message)
        : std::runtime_error(message), loc_(std::move(loc)) {}
    explicit InputError(const std::string& message) : std::runtime_error(message) {}

    const SourceLoc& loc() const { return loc_; }
    /// The full diagnostic: "file:line:col: error: message".
    std::string diagnostic() const;

private:
    SourceLoc loc_;
};

/// The machine failed us: a file cannot be written, memory ran out. Exit code 1.
class RuntimeFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace strahl
