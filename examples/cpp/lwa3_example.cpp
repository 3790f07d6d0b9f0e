// Loads the LWA3 URDF shipped with mobman, prints the flange pose at q = 0
// and the Jacobian at a bent configuration.
#include <iostream>
#include <mobman/io/urdf.hpp>
#include <mobman/kinematics/jacobian.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: lwa3_example PATH/TO/lwa3.urdf\n";
    return 2;
  }
  const mobman::ArmModel arm = mobman::load_urdf_file(argv[1], "base_link", "flange");
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();
  std::cout << "flange at q=0: " << mobman::forward_kinematics(arm, q).p.transpose() << "\n";
  q << 0.1, 0.5, -0.3, 1.2, 0.2, -0.7, 0.4;
  mobman::Jacobian J;
  mobman::jacobian(arm, q, J);
  std::cout << "Jacobian at q = " << q.transpose() << ":\n" << J << "\n";
}
