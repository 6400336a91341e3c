#pragma once
// A ZIP archive of a few text files, stored (not compressed), for downloading a program whose
// files belong together (KRL's .src and .dat). Every entry is dated 1980-01-01 00:00, so the same
// files always give the same bytes.
#include <string>
#include <vector>

namespace mortar::studio::internal {

struct ArchiveFile {
  std::string name;  // a plain file name, no folders
  std::string bytes;
};

std::string zip_archive(const std::vector<ArchiveFile>& files);

// CRC-32 (ISO-HDLC, the one ZIP uses) of `bytes`.
unsigned long crc32(const std::string& bytes);

}  // namespace mortar::studio::internal
