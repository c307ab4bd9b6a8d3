// rigidbatch: convert, transform and evaluate pose streams (trajectories) from the command line.
#include <iostream>

#include "common.hpp"
#include "rigidbatch/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"rigidbatch: convert, transform and evaluate pose streams (TUM, KITTI, EuRoC, .npy) and point clouds"};
  app.require_subcommand(1);
  rbtool::global_options g;
  app.add_option("--threads", g.threads, "threads for parsing and kernels (0: OpenMP's default)");
  app.add_option("--arch", g.arch, "instruction set of the kernels (sse2, sse4_2, avx2, avx512)");
  const rbtool::command commands[] = {rbtool::add_convert(app), rbtool::add_transform(app),
                                      rbtool::add_transform_cloud(app),
                                      rbtool::add_relative(app), rbtool::add_resample(app),
                                      rbtool::add_velocity(app),
                                      rbtool::add_ape(app),      rbtool::add_rpe(app),
                                      rbtool::add_info(app),     rbtool::add_demo(app)};
  try {
    app.parse(argc, argv);
    rbtool::apply(g);
    for (const auto& c : commands)
      if (c.app->parsed()) c.run();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint
    return rbtool::exit_usage;
  } catch (const rbtool::usage_error& e) {
    std::cerr << "rigidbatch: " << e.what() << "\n";
    return rbtool::exit_usage;
  } catch (const rigidbatch::trajectory::io_error& e) {
    std::cerr << "rigidbatch: error: " << e.what() << "\n";
    return rbtool::exit_data;
  } catch (const rigidbatch::error& e) {
    std::cerr << "rigidbatch: error: " << e.what() << "\n";
    return rbtool::exit_data;
  } catch (const std::exception& e) {
    std::cerr << "rigidbatch: error: " << e.what() << "\n";
    return rbtool::exit_data;
  }
  return 0;
}
