// The one deepest-point LP (polytope/deepest_point.hpp) against a brute-force reference: the optimum of
// max s s.t. a_k.x + s <= b_k lies at a vertex of the (x, s) region, where four rows are tight, so
// enumerating every 4-subset of rows, solving it and keeping the best feasible one gives the exact answer.
#include "polytope/deepest_point.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "polytope/box.hpp"
#include "tests/support/random_vector.hpp"

namespace topomap::polytope {
namespace {

constexpr double kFeasible = 1e-9;  // metres: how far a brute-force vertex may violate a row

/// max s over all vertices of the (x, s) region; -inf when none is feasible.
double brute_force_depth(const Eigen::MatrixX3d& A, const Eigen::VectorXd& b) {
  const int m = static_cast<int>(A.rows());
  double best = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k)
        for (int l = k + 1; l < m; ++l) {
          Eigen::Matrix4d M;
          Eigen::Vector4d h;
          int r = 0;
          for (int row : {i, j, k, l}) {
            M.row(r) << A(row, 0), A(row, 1), A(row, 2), 1.0;
            h(r++) = b(row);
          }
          const Eigen::FullPivLU<Eigen::Matrix4d> lu(M);
          if (!lu.isInvertible()) continue;
          const Eigen::Vector4d z = lu.solve(h);
          if (((A * z.head<3>()).array() + z(3) - b.array()).maxCoeff() > kFeasible) continue;
          best = std::max(best, z(3));
        }
  return best;
}

/// A random bounded polytope: `planes` random halfspaces around `centre` plus a 20 m box.
void random_polytope(std::mt19937& rng, int planes, const Eigen::Vector3d& centre, Eigen::MatrixX3d& A,
                     Eigen::VectorXd& b) {
  std::normal_distribution<double> g(0.0, 1.0);
  A.resize(planes + 6, 3);
  b.resize(planes + 6);
  for (int k = 0; k < planes; ++k) {
    const Eigen::Vector3d n = topomap::testing::random_vector(g, rng).normalized();
    A.row(k) = n.transpose();
    b(k) = n.dot(centre) + g(rng) * 2.0;  // some offsets negative: the region can be empty
  }
  for (int f = 0; f < 6; ++f) {
    const Plane p = box_plane(Box{}, -centre, f);  // the box around centre, in the input frame
    A.row(planes + f) = p.n.transpose();
    b(planes + f) = p.offset;
  }
}

TEST(DeepestPoint, MatchesBruteForceOnRandomPolytopesIncludingEmptyOnes) {
  std::mt19937 rng(11);
  DeepestPointLp lp;
  int empty = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::MatrixX3d A;
    Eigen::VectorXd b;
    random_polytope(rng, 4 + trial % 14, Eigen::Vector3d(0.5, -1.0, 2.0), A, b);
    const DeepestPoint found = lp.solve(A, b);
    ASSERT_TRUE(found.solved) << "trial " << trial;
    const double reference = brute_force_depth(A, b);
    EXPECT_NEAR(found.depth, reference, 1e-9) << "trial " << trial;
    EXPECT_NEAR(-((A * found.point - b).maxCoeff()), found.depth, 1e-9) << "the point has that depth";
    empty += found.depth < 0.0 ? 1 : 0;
  }
  EXPECT_GT(empty, 10) << "the trials include regions without interior (negative depth)";
  EXPECT_LT(empty, 290);
}

TEST(DeepestPoint, EqualPlanesDoNotMakeTheBasisSingular) {
  // A re-oriented face of two facets gives two equal planes. In this polytope (a generate() case with the
  // query a micrometre below the box top), the duplicate of a tight row entered the basis and the solver
  // returned "solved" with a NaN depth.
  const double rows[][4] = {
      {-0.78264974669831899, 0.21133290977830207, 0.58548934681827758, 0.11158982515034951},
      {-0.78264974669831899, 0.21133290977830207, 0.58548934681827758, 0.11158982515034951},
      {-0.99999561419516336, 0.0029399320897963376, -0.00035831514768629137, 0.40767925231661223},
      {-0.99999561419516336, 0.0029399320897963376, -0.00035831514768629137, 0.40767925231661223},
      {-1, 0, 0, 1.2426857307760102},
      {1, 0, 0, 0.059598400466150281},
      {0, -1, 0, 0.93294592103548268},
      {0, 1, 0, 0.91605888405102576},
      {0, 0, -1, 7.8248639311717278},
      {0, 0, 1, 1.000000000139778e-06}};
  Eigen::MatrixX3d A(10, 3);
  Eigen::VectorXd b(10);
  for (int k = 0; k < 10; ++k) A.row(k) << rows[k][0], rows[k][1], rows[k][2], b(k) = rows[k][3];
  DeepestPointLp lp;
  const DeepestPoint found = lp.solve(A, b);
  ASSERT_TRUE(found.solved);
  EXPECT_NEAR(found.depth, brute_force_depth(A, b), 1e-9);
  EXPECT_NEAR(-((A * found.point - b).maxCoeff()), found.depth, 1e-9);

  // Random polytopes with every plane given twice or three times: the same answer as without the copies.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::MatrixX3d A1;
    Eigen::VectorXd b1;
    random_polytope(rng, 4 + trial % 10, Eigen::Vector3d(3.0, -2.0, 1.0), A1, b1);
    const int copies = 2 + trial % 2;
    Eigen::MatrixX3d Ak(A1.rows() * copies, 3);
    Eigen::VectorXd bk(A1.rows() * copies);
    for (Eigen::Index r = 0; r < Ak.rows(); ++r) {
      Ak.row(r) = A1.row(r % A1.rows());  // the copies interleaved with the other rows
      bk(r) = b1(r % A1.rows());
    }
    const DeepestPoint single = lp.solve(A1, b1), repeated = lp.solve(Ak, bk);
    ASSERT_TRUE(single.solved && repeated.solved) << "trial " << trial;
    EXPECT_NEAR(repeated.depth, single.depth, 1e-9) << "trial " << trial;
    EXPECT_TRUE(std::isfinite(repeated.depth) && repeated.point.allFinite()) << "trial " << trial;
  }
}

TEST(DeepestPoint, NearlyParallelPlanesGiveAFeasiblePoint) {
  // A generate() case (random halfspace cloud, the query a micrometre inside the box's +x face): the box's
  // -x face and a facet plane 2.2e-4 rad from it were both tight, and the null-space projector computed
  // through an explicit inverse moved the point off the null space; the vertex of the final basis lay
  // 11 m outside the box's +y face, with the right depth.
  const double rows[][4] = {
      {0, 0.65752598532852558, 0.75343186726986244, 2.4513086977767822},
      {0, -0.5246982975140716, -0.85128825704683309, 3.3570711229694892},
      {0.73986145845910833, -0.67096621342268281, -0.04908525982398497, 2.1291781546149871},
      {-0.26959373726298735, 0.243791338590504, 0.93160345644315079, 2.3997827670944933},
      {-0.6894087204173649, -0.72437256726942079, 0, 3.0362443505686043},
      {-0.99999997626875459, 0, 0.00021785887677264469, 1.2299346948666805},
      {0, -0.5246982975140716, -0.85128825704683309, 3.3570711229694892},
      {-0.91862269055389689, 0.2082031057488829, 0.33583302273010451, 1.9271324729543615},
      {-0.99786532156888041, -0.031251190539269551, 0.05734250692211685, 1.3341317012442528},
      {0.97213194842591011, -0.23443437215912613, 0, 0.7082335970067819},
      {-0.65654447702223784, -0.52815503097897443, 0.53851797829152814, 2.9504986490724958},
      {-0.74539866157389878, -0.57137555755857583, 0.34338143157204465, 2.7175053509084939},
      {-0.49263685836828514, -0.86243528207288189, 0.11625106456671627, 3.2365866600857331},
      {0.62394563391492308, 0.07682674186864677, 0.77768213149869481, 0.79722819209418261},
      {0.68958207506240476, 0.024984384759525111, 0.72377644495439053, 0.71275003904358791},
      {0.46589840047638426, 0.51095219016951532, 0.72240330826659582, 1.9346205748677738},
      {-0.26067743173697727, 0.55908373518289622, 0.78706585088984449, 2.4367285916728219},
      {0.24810420607186248, 0.22468040482599186, 0.94231789679315714, 1.3480433985846545},
      {-0.0090055153693092294, 0.65049638914116392, 0.75945595554136036, 2.4392365803680875},
      {0.38528337812198138, 0.52749365523046865, 0.75717049746705922, 2.0258845717486111},
      {-1, 0, 0, 1.2298873890124007},
      {1, 0, 0, 9.9999999925159955e-07},
      {0, -1, 0, 6.2710976965348522},
      {0, 1, 0, 3.4791136655219788},
      {0, 0, -1, 2.0814844530156336},
      {0, 0, 1, 4.8147905128516388},
  };
  const int count = static_cast<int>(sizeof(rows) / sizeof(rows[0]));
  Eigen::MatrixX3d A(count, 3);
  Eigen::VectorXd b(count);
  for (int k = 0; k < count; ++k) A.row(k) << rows[k][0], rows[k][1], rows[k][2], b(k) = rows[k][3];
  DeepestPointLp lp;
  const DeepestPoint found = lp.solve(A, b);
  ASSERT_TRUE(found.solved);
  EXPECT_NEAR(found.depth, brute_force_depth(A, b), 1e-9);
  EXPECT_NEAR(-((A * found.point - b).maxCoeff()), found.depth, 1e-9) << "the point is inside, that deep";

  // Random polytopes where each plane has a twin turned by 1e-6 to 1e-3 rad about a random axis.
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::MatrixX3d A1;
    Eigen::VectorXd b1;
    random_polytope(rng, 4 + trial % 6, Eigen::Vector3d(-1.0, 0.5, 2.0), A1, b1);
    const double angle = std::pow(10.0, -6.0 + 3.0 * (trial % 4) / 3.0);
    Eigen::MatrixX3d A2(2 * A1.rows(), 3);
    Eigen::VectorXd b2(2 * A1.rows());
    for (Eigen::Index r = 0; r < A1.rows(); ++r) {
      const Eigen::Vector3d axis = topomap::testing::random_vector(g, rng).normalized();
      const Eigen::Vector3d n = A1.row(r).transpose();
      A2.row(2 * r) = n.transpose();
      A2.row(2 * r + 1) = (Eigen::AngleAxisd(angle, axis) * n).transpose();
      b2(2 * r) = b1(r);
      b2(2 * r + 1) = b1(r) + 1e-5 * g(rng);
    }
    const DeepestPoint twin = lp.solve(A2, b2);
    ASSERT_TRUE(twin.solved) << "trial " << trial;
    EXPECT_NEAR(twin.depth, brute_force_depth(A2, b2), 1e-9) << "trial " << trial;
    EXPECT_NEAR(-((A2 * twin.point - b2).maxCoeff()), twin.depth, 1e-9) << "trial " << trial;
  }
}

/// Solves {A x <= b} for the rows {a, b} and checks the answer against brute force.
void expect_deepest_point(const std::vector<std::array<double, 4>>& rows, const std::string& what) {
  const auto count = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixX3d A(count, 3);
  Eigen::VectorXd b(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const auto& r = rows[static_cast<std::size_t>(k)];
    A.row(k) << r[0], r[1], r[2];
    b(k) = r[3];
  }
  DeepestPointLp lp;
  const DeepestPoint found = lp.solve(A, b);
  ASSERT_TRUE(found.solved) << what;
  EXPECT_NEAR(found.depth, brute_force_depth(A, b), 1e-9) << what;
  EXPECT_NEAR(-((A * found.point - b).maxCoeff()), found.depth, 1e-9)
      << what << ": the point is inside, that deep";
}

TEST(DeepestPoint, ABasisNearlySingularOnTheWayStillEndsAtTheOptimum) {
  // The Chebyshev balls of two generate() cases (nearly flat clouds moved 1e6 m away, seeds 18218 and
  // 43229 of GenerateStress): Bland's rule let rows nearly parallel to the move enter (four planes equal
  // to 1e-10, and planes 1e-4 apart), the multipliers reached 1e8, and the final vertex lay 0.48 m and
  // 3.4 mm beyond a row, with depths 4e-3 and 4e-5 m too large. The vertex is now checked; near copies
  // merged and Harris' ratio test solve them.
  expect_deepest_point(
      {{0.096201790281916486, 0.99281535507092067, -0.071153961814897776, 5.8496634543316786},
       {-0.062237183179416102, 0.8889767061408469, 0.45370359153180845, 5.2092926400198234},
       {-0.67269135915282252, -0.67277825916832423, 0.30798660573402797, 2.5370981419560361},
       {0.61519737164264277, -0.23831783271099097, 0.75148972350652965, 2.9215093381323154},
       {-0.0017304852193199382, -0.0054538035885592145, 0.99998363058968276, 1.0904025573906397},
       {-0.99999895682466899, 7.5148387790673033e-05, -0.0014424639661145227, 1.2146752135828351},
       {-0.82831898591567354, -0.5425544844346375, 0.13972218503693257, 1.4821639500923407},
       {-0.82831898543028848, -0.54255448430612707, 0.13972218841347309, 1.4821639522780796},
       {-0.69442105025592116, 0.010792630108653624, 0.71948795966075862, 1.5269312408593509},
       {0.99999789893799118, 0.00023219651409628667, 0.0020367141139773352, 4.0151502383966537},
       {0.74547909988786454, 0.6648310132324311, -0.047546140481835399, 5.4463005360426404},
       {0.83015528699848373, 0.075271142726817467, -0.55242778219516109, 3.8886933910338142},
       {0.77417827698436792, 0.62807686517951322, -0.078533094118279925, 5.4231220053817308},
       {-0.76834909019357778, -0.5654977842221951, -0.2997531178127909, 2.5422721847181955},
       {-0.99996039854609675, 0.0013587374620465497, 0.0087951789089549329, 1.2182853671237841},
       {0.14270964529621494, 0.90689664961666805, -0.3964497749444324, 5.8853001013786672},
       {0.0030723662675421295, 0.0049903730675337167, -0.99998282822364759, 2.1627786623834786},
       {0.22895596672893614, 0.5150981216888959, -0.82598613204568361, 4.3952686971984916},
       {-0.70162594025857206, -0.50371883323915478, -0.50397259548159878, 2.715286533276994},
       {-0.50021327619393119, -0.35606536835078245, -0.78930610778110388, 2.8525528777993814},
       {0.10690745309040377, 0.048693199425839342, -0.99307591291068908, 2.1807692789013795},
       {-0.011233450313539423, 0.024515377900165881, -0.99963633679476904, 2.0138177570237623},
       {-0.78288229415286914, -0.60610425121366873, 0.14047401952908684, 1.8750135287384546},
       {-0.047934387002208707, 0.84211335235558704, 0.53716607890591672, 4.9864255235705857},
       {-0.9995878178986074, 0.0071199159352326648, -0.027811887849904376, 1.2570052269192968},
       {-0.29768181555224715, -0.0045618467052640334, 0.95465424434407442, 1.2828649655791269},
       {-0.60132711004746275, -0.00010339919381415407, -0.79900293868706984, 2.3245763026653687},
       {-0.9355301566701939, 0.014437430674741509, 0.35295167736696548, 1.4634719110413115},
       {0.027673103153223827, -0.011509229803641734, 0.99955076759072026, 1.16538893332224},
       {0.9973159629594891, -0.01627773076435492, 0.071385611346756597, 3.9974219727526545},
       {0.95043255848372477, -0.085260727572177952, 0.29901264205371636, 3.916204281149736},
       {-0.012294987389136832, 0.0052931590470517501, 0.99991040386246788, 1.0828952948557877},
       {-0.027109406966656934, 0.0045104990927252505, 0.99962229639591904, 1.0940660652477316},
       {-0.99853539122311341, 0.010990587786992207, 0.052974328263794598, 1.252995349939797},
       {-0.053760610359009808, 0.77297946447319588, 0.63214914717696014, 4.6658677117624299},
       {-0.010620868076210814, 0.0078015420841348196, 0.99991316278085729, 1.0937487963245669},
       {-0.0049024693898447125, 0.020408157154124675, 0.99977971219436856, 1.1509444368796209},
       {0.01897561136295341, 0.16608954499732576, 0.98592808521513542, 1.8429193951569369},
       {0.020091103254302949, 0.47340964768671395, 0.88061322556907251, 3.2744536285069574},
       {0.0035782475497509246, 0.52577274002380525, 0.85061755330602773, 3.5231530575518093},
       {-0.82831898645812307, -0.54255448280740481, 0.13972218813981263, 1.4821639438138068},
       {-0.78541870624742616, -0.60493909939752366, 0.13101962409018206, 1.8753096863231524},
       {-0.78432461875875659, -0.60491110771807743, 0.13754070004264113, 1.8651539247673892},
       {0.49658757427438677, 0.86680046682575396, -0.045362228637220371, 5.5248984874226199},
       {0.88871162086483413, 0.064058209822801027, -0.45396938299195616, 4.0067721284859159},
       {0.99998269335320467, 0.0014026478247435249, -0.0057136304702502631, 4.0217999394231096},
       {0.62014789136701343, 0.4386707775688693, 0.65037261761252729, 3.6133858819548408},
       {0.069715008688630953, 0.99673921275860133, -0.040629537443932238, 5.8462111935617829},
       {-0.051931425919962464, 0.91799105711618201, 0.393186401159341, 5.370693328232413},
       {-0.91670938803187185, 0.3780792249222657, 0.12922847045604904, 2.9855976342614006}},
      "seed 18218");
  expect_deepest_point(
      {{-0.85039994731799662, 0.19150349075870457, -0.49004728611510445, 1.4040303937794261},
       {-0.82922653510658439, -0.22676580646350153, -0.51084305074463565, 2.2513963413018496},
       {0.99997236192732786, 0.0049828349337551316, 0.0055178562417245655, 2.670458350522793},
       {0.99997332594892929, 0.0049095656265291665, 0.0054077311319139241, 2.6709923696711724},
       {-0.9999612296297048, 0, -0.0088056366861695434, 1.1020674149526861},
       {-0.83320006173466343, -0.22316913772077274, -0.505937934033731, 2.2288104337148189},
       {-0.75151709985539106, -0.32520321841321331, -0.57399034430783757, 3.0385151610610204},
       {-0, -0.79840762329768522, -0.60211732001341867, 6.9194937964869156},
       {-0.81041268871388061, 0.015895884982856531, -0.58564374393666185, 1.2483062039589234},
       {0.83667134427214185, -0.37375473952370453, -0.40036040807928902, 5.2831871035628808},
       {-0.810412688671036, 0.015895884874355604, -0.58564374399889529, 1.2483062042135946},
       {0.99816560348695516, -0.03631059774957545, -0.048445521016818101, 2.9803486845991207},
       {-0.99987689484659492, 0.0015588529742658053, -0.015612979514996963, 1.1003368632874522},
       {-0.88503372402389568, 0.15073823436770872, -0.44044669602586473, 1.2431187068765741},
       {-0.81041268861210491, 0.015895884859364839, -0.58564374408085085, 1.2483062046959048},
       {-0.99891859520672532, 0.008686518602329692, -0.045674769236346398, 1.0937921460825812},
       {-0.81041268863022597, 0.015895884802633372, -0.58564374405731501, 1.2483062045898083},
       {0.47722673048148651, 0.5332879469879277, 0.69846876330395169, 3.8254124366975484},
       {-0.7882311360983878, 0.26502042742033571, -0.55538801673693627, 1.7400656982477274},
       {0.91500118941406872, 0.33331273948301687, -0.22732232857589277, 4.2876781860217728},
       {0.29382457447892479, 0.35746012819194645, 0.88650401927192413, 3.2199447396362855},
       {0.88667911350177131, 0.032913845864264393, 0.46121234635483949, 2.9418856442227188},
       {0.27181084851445958, 0.87891797215948453, 0.39194650252924734, 5.7248245081149127},
       {0.99129000782214183, 0.12785327561218038, -0.031585761146658585, 3.0467592818827858},
       {0.67522201267474613, 0.44738354509572142, 0.58644965442657537, 3.7494207876857648},
       {-0.77188666030808539, 0.28947836106441155, -0.5660329161046137, 1.8776555916798841},
       {-0.56002938537716251, 0.57544886706638521, -0.59600812822149607, 3.2359527419606198},
       {0.071421302403442466, 0.77813022460250181, -0.62402912682266376, 5.4240914988640236},
       {0, 0, 1, 1.8879584698142655}},
      "seed 43229");
}

TEST(DeepestPoint, TwoSetsAreTheirIntersection) {
  std::mt19937 rng(5);
  DeepestPointLp lp;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::MatrixX3d A1, A2;
    Eigen::VectorXd b1, b2;
    random_polytope(rng, 6, Eigen::Vector3d::Zero(), A1, b1);
    random_polytope(rng, 6, Eigen::Vector3d(3.0, 0.0, 0.0), A2, b2);
    Eigen::MatrixX3d A(A1.rows() + A2.rows(), 3);
    Eigen::VectorXd b(b1.size() + b2.size());
    A << A1, A2;
    b << b1, b2;
    const DeepestPoint pair = lp.solve(A1, b1, A2, b2);
    ASSERT_TRUE(pair.solved);
    EXPECT_NEAR(pair.depth, brute_force_depth(A, b), 1e-9) << "trial " << trial;
  }
}

TEST(DeepestPoint, FarFromTheOriginKeepsMetreAccuracy) {
  // The LP shifts to a nearby origin, so 1e6 m offsets cost no more than rounding of the coordinates.
  std::mt19937 rng(7);
  DeepestPointLp lp;
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::MatrixX3d A;
    Eigen::VectorXd b;
    random_polytope(rng, 10, Eigen::Vector3d::Zero(), A, b);
    const DeepestPoint near = lp.solve(A, b);
    const Eigen::Vector3d shift(1e6, -2e6, 5e5);
    const DeepestPoint far = lp.solve(A, b + A * shift);
    ASSERT_TRUE(near.solved && far.solved);
    EXPECT_NEAR(far.depth, near.depth, 1e-6) << "trial " << trial;
  }
}

TEST(DeepestPoint, PlanesOverloadAgreesWithTheMatrixForm) {
  Planes planes;
  Eigen::MatrixX3d A(6, 3);
  Eigen::VectorXd b(6);
  for (int f = 0; f < 6; ++f) {
    planes.push_back(
        box_plane(Box{Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(1, 4, 3)}, Eigen::Vector3d::Zero(), f));
    A.row(f) = planes.back().n.transpose();
    b(f) = planes.back().offset;
  }
  DeepestPointLp lp;
  const DeepestPoint from_planes = lp.solve(planes);
  const DeepestPoint from_matrix = lp.solve(A, b);
  EXPECT_DOUBLE_EQ(from_planes.depth, 1.0);
  EXPECT_DOUBLE_EQ(from_matrix.depth, 1.0);
  EXPECT_NEAR(from_planes.point.x(), 0.0, 1e-12);
}

TEST(DeepestPoint, KnownBoxesTheirOverlapAndTheirGap) {
  Eigen::MatrixX3d A(6, 3);
  A << -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 0, 1;
  Eigen::VectorXd box(6), shifted(6), apart(6);
  box << 0, 2, 0, 2, 0, 2;       // [0,2]^3
  shifted << -1, 3, 0, 2, 0, 2;  // [1,3] x [0,2] x [0,2]
  apart << -3, 4, 0, 2, 0, 2;    // [3,4] x ...: a gap of 1 m along x
  DeepestPointLp lp;
  const DeepestPoint inside = lp.solve(A, box);
  EXPECT_NEAR(inside.depth, 1.0, 1e-12);
  EXPECT_NEAR((inside.point - Eigen::Vector3d(1, 1, 1)).norm(), 0.0, 1e-12);
  const DeepestPoint overlap = lp.solve(A, box, A, shifted);
  EXPECT_NEAR(overlap.depth, 0.5, 1e-12);
  EXPECT_NEAR(overlap.point.x(), 1.5, 1e-12);
  EXPECT_NEAR(lp.solve(A, box, A, apart).depth, -0.5, 1e-12);
}

TEST(DeepestPoint, UnboundedIsNotSolved) {
  Eigen::MatrixX3d A(4, 3);
  A << 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1;  // nothing bounds -x, -y, -z
  DeepestPointLp lp;
  EXPECT_FALSE(lp.solve(A, Eigen::VectorXd::Ones(4)).solved);
}

TEST(DeepestPoint, FewerThanFourRowsIsNotSolved) {
  DeepestPointLp lp;
  Eigen::MatrixX3d A(3, 3);
  A.setIdentity();
  EXPECT_FALSE(lp.solve(A, Eigen::VectorXd::Ones(3)).solved);
}

}  // namespace
}  // namespace topomap::polytope
