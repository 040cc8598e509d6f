#pragma once
// A goniometric intensity table in the C-gamma system (photometric type C): gamma = 0 is
// the nadir of the luminaire (its local -z), C = 0 along local +x, C = 90 along local +y.
// Intensities are interpolated bilinearly in (C, gamma); emission is sampled from a
// 1-degree piecewise-constant table of the interpolated intensity (a cell whose centre is
// dark by its brightest corner, so that no direction that emits is left out), with a
// weight that corrects for the table, and the distribution is normalized by the flux the
// cell centres integrate to.

#include <string>
#include <vector>

#include "core/vec3.h"

namespace stokeslux {

// What a photometric file declares beside its table, for the luminaire report.
// One of an EULUMDAT file's standard sets of lamps (fields 26a-26f, one block a set): the
// number of lamps (negative in some files for absolute photometry), their type, the set's
// total flux (lm), colour temperature and rendering (text as the file writes them), watts.
struct LampSet {
  double count = 0;
  std::string type;
  double flux = 0;
  std::string color_temperature, color_rendering;
  double watts = 0;
};

struct PhotometricInfo {
  std::string file;        // the path read
  std::string format;      // "IES LM-63-2002", "EULUMDAT", ...
  double lamp_lumens = 0;  // the lamps' declared flux (lm); 0: absolute photometry
  // EULUMDAT: every lamp set the file lists, and which one (1-based) scales the table.
  std::vector<LampSet> lamp_sets;
  int lamp_set = 0;           // 0: the format has no sets (IES)
  double ballast_factor = 1;  // applied to the table's values (IES); 1 where none is declared
  double declared_lor = 0;    // the light output ratio the file states (EULUMDAT), 0: none
  // The luminous opening (m): a rectangle width x length, or a disc of diameter `width`
  // (round), with a height for luminous sides; 0 where the file gives none.
  double width = 0, length = 0, height = 0;
  bool round = false;
};

class Photometry {
 public:
  // c_angles ascending in [0, 360), gamma_angles ascending in [0, 180] (degrees);
  // candela[i][j] at c_angles[i], gamma_angles[j]. Full C range: symmetric files are
  // expanded by their readers. Outside the gamma range the intensity is 0.
  Photometry(std::vector<double> c_angles, std::vector<double> gamma_angles,
             std::vector<std::vector<double>> candela);

  // Intensity (cd) in the luminaire's local direction d (unit), and at (C, gamma) in
  // degrees.
  double intensity(const Vec3& local_dir) const;
  double intensity(double c_deg, double gamma_deg) const;
  // The flux the table emits (lm).
  double flux() const { return flux_; }
  // A local direction drawn with density proportional to the tabulated intensity, and
  // intensity(d) / (flux() * pdf(d)), the weight that corrects for the table's 1-degree steps.
  Vec3 sample(double u1, double u2, double& weight) const;

  // The largest tabulated intensity (cd) and its (C, gamma) in degrees: bilinear
  // interpolation takes its largest value at a node of the table.
  double peak(double& c_deg, double& gamma_deg) const;
  // The gamma range (degrees) outside which the intensity is 0 in every C plane: the
  // interpolation reaches one node beyond the first and last lit ones. lo > hi: dark.
  void lit_gamma_range(double& lo_deg, double& hi_deg) const;

  PhotometricInfo info;

 private:
  std::vector<double> c_, gamma_;
  std::vector<std::vector<double>> cd_;
  std::vector<double> cell_cdf_;     // over kCells gamma x C cells of 1 degree, of cell_sample_
  std::vector<double> cell_value_;   // interpolated intensity at each cell centre
  std::vector<double> cell_sample_;  // what a cell is sampled by: its centre's, or if that is
                                     // 0 its brightest corner's intensity
  double flux_ = 0;                  // the cell centres' integral: the distribution's normalization
  double sampled_ = 0;               // the sampling table's integral
};

}  // namespace stokeslux
