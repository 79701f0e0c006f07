// The first word of a command line that is not a global option must name a subcommand;
// where it does not, say so and name the closest subcommand (edit distance), as git does.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

#include "app/commands.hpp"

namespace conepen::app {

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

}  // namespace

std::string unknown_subcommand(const CLI::App& cli, int argc, char** argv) {
    // Global options that take a value: their value is not the subcommand.
    const std::vector<std::string> with_value = {"--threads", "--checkpoint-every"};
    for (int i = 1; i < argc; ++i) {
        const std::string word = argv[i];
        if (word.empty()) continue;
        if (word[0] == '-') {
            if (word.find('=') == std::string::npos &&
                std::find(with_value.begin(), with_value.end(), word) != with_value.end())
                ++i;
            continue;
        }
        std::string best;
        std::size_t best_distance = std::string::npos;
        for (const CLI::App* sub : cli.get_subcommands([](const CLI::App*) { return true; })) {
            if (sub->get_name() == word) return "";
            const std::size_t d = edit_distance(word, sub->get_name());
            if (d < best_distance) {
                best_distance = d;
                best = sub->get_name();
            }
        }
        std::string msg = "unknown subcommand '" + word + "'";
        if (!best.empty() && best_distance <= std::max<std::size_t>(2, best.size() / 3))
            msg += "; did you mean '" + best + "'?";
        return msg + " (conepen --help lists them)";
    }
    return "";
}

}  // namespace conepen::app
