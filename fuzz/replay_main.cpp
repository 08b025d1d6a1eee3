// A main for fuzz targets built without libFuzzer (gcc, or any compiler): runs the target once
// on every file named, and on every file below every folder named (sub-folders included, as
// libFuzzer reads a corpus), so that the checked-in corpora and regression inputs run in every
// build. Exit 0 when all ran (a violated invariant aborts).
//
//   fuzz_api-replay fuzz/corpus/api fuzz/regressions/api
#include <dirent.h>
#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

namespace {

int run_file(const std::string &path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) return std::fprintf(stderr, "cannot read %s\n", path.c_str()), -1;
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    return 1;
}

int run_path(const std::string &path) {
    struct stat info;
    if (stat(path.c_str(), &info) != 0) return std::fprintf(stderr, "no such path %s\n", path.c_str()), -1;
    if (!S_ISDIR(info.st_mode)) return run_file(path);
    DIR *dir = opendir(path.c_str());
    if (!dir) return -1;
    std::vector<std::string> names;
    while (dirent *entry = readdir(dir))
        if (entry->d_name[0] != '.') names.push_back(entry->d_name);
    closedir(dir);
    int count = 0;
    for (const std::string &name : names) {
        const int n = run_path(path + "/" + name);
        if (n < 0) return -1;
        count += n;
    }
    return count;
}

}  // namespace

int main(int argc, char **argv) {
    int total = 0;
    for (int i = 1; i < argc; ++i) {
        const int n = run_path(argv[i]);
        if (n < 0) return 1;
        total += n;
    }
    std::printf("%d inputs ran clean\n", total);
    return 0;
}
