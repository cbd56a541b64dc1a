// SPDX-License-Identifier: MIT
// A stream buffer that cannot seek, for the readers' tests and fuzz targets.
#ifndef PATHFINDER_TESTS_PIPE_BUFFER_HPP
#define PATHFINDER_TESTS_PIPE_BUFFER_HPP

#include <ios>
#include <sstream>
#include <string>

namespace pathfinder::testing {

/// A stream buffer that cannot seek, like a pipe: readers cannot learn how much input is left,
/// and must accept from it exactly what they accept from a seekable stream.
class pipe_buffer : public std::stringbuf {
  public:
    /// A buffer reading `text`.
    explicit pipe_buffer(const std::string &text) : std::stringbuf{text, std::ios::in} {}

  protected:
    pos_type seekoff(off_type, std::ios_base::seekdir, std::ios_base::openmode) override {
        return pos_type(off_type(-1));
    }
    pos_type seekpos(pos_type, std::ios_base::openmode) override { return pos_type(off_type(-1)); }
};

} // namespace pathfinder::testing

#endif
