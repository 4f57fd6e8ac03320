#pragma once
// A PLY file's structure, checked before Assimp reads it (ply_loader.cpp).
// Assimp trusts what a file says: it sizes a list by the count the file gives
// before it reads a single item ("3111111111 0 1 2" asks for gigabytes), it
// reads a 32-bit count from an ASCII 'uchar', and a float whose digits
// overflow leaves its cursor where it was, so the next value re-reads them as
// a count. Both found by the fuzzer. So tracelab walks the whole file first,
// in the order Assimp reads it, and refuses what Assimp would misread:
//  - the header: keywords, types, one 'format', every element's count bounded
//    by the bytes after the header;
//  - an ASCII body: one line per element, each value a number that Assimp's
//    parser reads to its end and in its type's range, each list count no more
//    than the values left on its line; text only (Assimp's line reader skips
//    to the next '\n' from a NUL, form feed or lone '\r');
//  - a binary body: each list's items within the bytes left.
// Then Assimp's allocations are bounded by the file's size. Assimp gets only
// the 'vertex' and 'face' elements, under a header rewritten from what was
// read: another element ("Vertex", as the fuzzer found, made Assimp read the
// face's count from the first vertex's bytes) is ignored with a warning.
#include <string>

#include "tracer/scene/warning_sink.h"

namespace tracer {

// The file as Assimp is to read it. Throws InputError naming the file and
// the line (ASCII, header) or the byte offset (binary) of the first thing
// that is wrong, or when there is no 'vertex' element.
std::string screened_ply(const std::string& bytes, const std::string& path,
                         const WarningSink& warn);

}  // namespace tracer
