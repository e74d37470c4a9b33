// offroad-plan: command-line front end of the planner (subcommands info, plan, grid).

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "grid_command.hpp"
#include "info_command.hpp"
#include "offroad/common/error.hpp"
#include "plan_command.hpp"

int main(int argc, char** argv) {
    CLI::App app{"offroad-plan: offline route planner for off-road vehicles"};
    app.require_subcommand(1);
    int exit_code = 0;
    offroad::cli::register_info_command(app, exit_code);
    offroad::cli::register_grid_command(app, exit_code);
    offroad::cli::register_plan_command(app, exit_code);
    if (argc > 1 && argv[1][0] != '-') {
        const std::string command = argv[1];
        bool known = false;
        for (const auto* sub : app.get_subcommands({})) known = known || sub->get_name() == command;
        if (!known) {
            std::cerr << "offroad-plan: error: unknown command '" << command
                      << "' (commands: info, plan, grid; see --help)\n";
            return 2;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "offroad-plan: error: " << e.what() << " (see --help)\n";
        return 2;
    } catch (const offroad::common::InputError& e) {
        std::cerr << "offroad-plan: error: " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        std::cerr << "offroad-plan: error: out of memory (try a larger --cell-size)\n";
        return 4;
    } catch (const std::exception& e) {
        std::cerr << "offroad-plan: internal error: " << e.what() << "\n";
        return 1;
    }
    return exit_code;
}
