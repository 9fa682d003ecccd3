// The tree algorithms must not allocate: Data is the whole workspace.
//
// This executable replaces every global operator new / delete with a counting version. Eigen does
// not allocate through operator new but through std::malloc (Eigen/src/Core/util/Memory.h), so on
// glibc the C allocation functions are interposed as well and forward to glibc's __libc_*
// entry points; a heap temporary inside an algorithm is then counted whichever way it is made.
// Under AddressSanitizer (which owns malloc) only operator new is counted.

#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "hybrid_models.hpp"
#include "module_chains.hpp"
#include "spindle/algorithms/aba.hpp"
#include "spindle/algorithms/center_of_mass.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/energy.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/algorithms/mass_matrix_and_rnea.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/constraint_embedding.hpp"
#include "spindle/hybrid/implicit_dynamics.hpp"
#include "test_models.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define SPINDLE_ALLOC_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SPINDLE_ALLOC_COUNT_MALLOC 0
#endif
#endif
#if !defined(SPINDLE_ALLOC_COUNT_MALLOC)
#if defined(__GLIBC__)
#define SPINDLE_ALLOC_COUNT_MALLOC 1
#else
#define SPINDLE_ALLOC_COUNT_MALLOC 0
#endif
#endif

namespace {

std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};

inline void noteAllocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Raw allocation, bypassing the counters.

#if SPINDLE_ALLOC_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}

namespace {
void* rawAlloc(std::size_t size) { return __libc_malloc(size == 0 ? 1 : size); }
void* rawAlignedAlloc(std::size_t size, std::size_t alignment) {
  return __libc_memalign(alignment, size == 0 ? 1 : size);
}
void rawFree(void* p) { __libc_free(p); }
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept {
  noteAllocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  noteAllocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  noteAllocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  noteAllocation();
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) noexcept { __libc_free(p); }
}
#else
namespace {
void* rawAlloc(std::size_t size) { return std::malloc(size == 0 ? 1 : size); }
void* rawAlignedAlloc(std::size_t size, std::size_t alignment) {
  const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
  return std::aligned_alloc(alignment, rounded == 0 ? alignment : rounded);
}
void rawFree(void* p) { std::free(p); }
}  // namespace
#endif

// ---------------------------------------------------------------------------------------------
// Counting global operator new / delete (all replaceable forms).

namespace {
void* countedNew(std::size_t size) {
  noteAllocation();
  void* p = rawAlloc(size);
  if (!p) throw std::bad_alloc();
  return p;
}
void* countedNew(std::size_t size, std::align_val_t al) {
  noteAllocation();
  void* p = rawAlignedAlloc(size, static_cast<std::size_t>(al));
  if (!p) throw std::bad_alloc();
  return p;
}
void* countedNewNothrow(std::size_t size) noexcept {
  noteAllocation();
  return rawAlloc(size);
}
void* countedNewNothrow(std::size_t size, std::align_val_t al) noexcept {
  noteAllocation();
  return rawAlignedAlloc(size, static_cast<std::size_t>(al));
}
}  // namespace

void* operator new(std::size_t size) { return countedNew(size); }
void* operator new[](std::size_t size) { return countedNew(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return countedNewNothrow(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return countedNewNothrow(size); }
void* operator new(std::size_t size, std::align_val_t al) { return countedNew(size, al); }
void* operator new[](std::size_t size, std::align_val_t al) { return countedNew(size, al); }
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return countedNewNothrow(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  return countedNewNothrow(size, al);
}

void operator delete(void* p) noexcept { rawFree(p); }
void operator delete[](void* p) noexcept { rawFree(p); }
void operator delete(void* p, std::size_t) noexcept { rawFree(p); }
void operator delete[](void* p, std::size_t) noexcept { rawFree(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { rawFree(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { rawFree(p); }
void operator delete(void* p, std::align_val_t) noexcept { rawFree(p); }
void operator delete[](void* p, std::align_val_t) noexcept { rawFree(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { rawFree(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { rawFree(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { rawFree(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { rawFree(p); }

// ---------------------------------------------------------------------------------------------

namespace {

using namespace spindle;

/// Number of allocations made while running f (counting is on only inside).
template <typename F>
long allocationsDuring(F&& f) {
  g_allocations.store(0);
  g_counting.store(true);
  f();
  g_counting.store(false);
  return g_allocations.load();
}

/// Keeps the compiler from eliding an allocation whose result is otherwise unused.
void* volatile g_sink = nullptr;

/// One model's workspace and a random state, all allocated before counting starts.
struct Fixture {
  const Model& model;
  Data data;
  VectorX q, v, a, tau;
  ExternalForces f_ext;
  Matrix6X J;
  int frame;

  explicit Fixture(const Model& m) : model(m), data(m), J(Matrix6X::Zero(6, m.nv)) {
    std::mt19937 rng(7);
    q = randomConfiguration(model, rng);
    v = test::randomVector(model.nv, rng);
    a = test::randomVector(model.nv, rng);
    tau = test::randomVector(model.nv, rng);
    f_ext.assign(model.nbodies, Force::Zero());
    for (int i = 1; i < model.nbodies; ++i) f_ext[i] = Force(test::randomVector(6, rng));
    frame = static_cast<int>(model.frames.size()) - 1;  // the last link of the document
  }
};

/// Runs `call` once to warm up, then asserts that a second run allocates nothing.
template <typename F>
void expectNoAllocation(const std::string& model, const char* what, F&& call) {
  call();
  const long n = allocationsDuring(call);
  EXPECT_EQ(n, 0) << model << ": " << what << " allocated " << n << " time(s)";
}

// The zero below is only meaningful if the counter sees allocations.
TEST(AllocationCounter, CountsOperatorNew) {
  const long n = allocationsDuring([] {
    std::vector<double> x(100, 1.0);
    g_sink = x.data();
  });
  EXPECT_GE(n, 1);
  const long m = allocationsDuring([] {
    int* p = new int(3);
    g_sink = p;
    delete p;
  });
  EXPECT_EQ(m, 1);
}

TEST(AllocationCounter, CountsEigenHeapTemporaries) {
#if SPINDLE_ALLOC_COUNT_MALLOC
  const long n = allocationsDuring([] {
    VectorX x = VectorX::Ones(64);
    g_sink = x.data();
  });
  EXPECT_GE(n, 1) << "Eigen allocates through std::malloc, which must be counted too";
#else
  GTEST_SKIP() << "malloc is not interposed in this build (sanitizer or non-glibc)";
#endif
}

TEST(AllocationCounter, IsOffOutsideTheWindow) {
  allocationsDuring([] {});
  std::vector<double> x(100, 1.0);
  g_sink = x.data();
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST(NoAllocation, Kinematics) {
  for (const auto& [name, model] : test::treeModels()) {
    Fixture fx(model);
    Data& d = fx.data;
    expectNoAllocation(name, "forwardKinematics(q)", [&] { forwardKinematics(model, d, fx.q); });
    expectNoAllocation(name, "forwardKinematics(q, v)", [&] { forwardKinematics(model, d, fx.q, fx.v); });
    expectNoAllocation(name, "forwardKinematics(q, v, a)", [&] { forwardKinematics(model, d, fx.q, fx.v, fx.a); });
    expectNoAllocation(name, "updateFramePlacements", [&] { updateFramePlacements(model, d); });
    expectNoAllocation(name, "framePlacement / frameVelocity / frameAcceleration", [&] {
      g_sink = const_cast<double*>(framePlacement(model, d, fx.frame).p.data());
      for (ReferenceFrame ref : {ReferenceFrame::Body, ReferenceFrame::Space, ReferenceFrame::WorldAligned}) {
        const Motion vf = frameVelocity(model, d, fx.frame, ref);
        const Motion af = frameAcceleration(model, d, fx.frame, ref);
        g_sink = const_cast<double*>(vf.w.data());
        g_sink = const_cast<double*>(af.w.data());
      }
    });
  }
}

TEST(NoAllocation, Dynamics) {
  for (const auto& [name, model] : test::treeModels()) {
    Fixture fx(model);
    Data& d = fx.data;
    expectNoAllocation(name, "rnea", [&] { rnea(model, d, fx.q, fx.v, fx.a); });
    expectNoAllocation(name, "rnea with external forces", [&] { rnea(model, d, fx.q, fx.v, fx.a, &fx.f_ext); });
    expectNoAllocation(name, "nonLinearEffects", [&] { nonLinearEffects(model, d, fx.q, fx.v); });
    expectNoAllocation(name, "generalizedGravity", [&] { generalizedGravity(model, d, fx.q); });
    expectNoAllocation(name, "crba", [&] { crba(model, d, fx.q); });
    expectNoAllocation(name, "massMatrixAndRnea", [&] { massMatrixAndRnea(model, d, fx.q, fx.v, fx.a, &fx.f_ext); });
    expectNoAllocation(name, "aba", [&] { aba(model, d, fx.q, fx.v, fx.tau); });
    expectNoAllocation(name, "aba with external forces", [&] { aba(model, d, fx.q, fx.v, fx.tau, &fx.f_ext); });
  }
}

TEST(NoAllocation, JacobiansAndEnergy) {
  for (const auto& [name, model] : test::treeModels()) {
    Fixture fx(model);
    Data& d = fx.data;
    forwardKinematics(model, d, fx.q);
    for (ReferenceFrame ref : {ReferenceFrame::Body, ReferenceFrame::Space, ReferenceFrame::WorldAligned}) {
      expectNoAllocation(name, "frameJacobian (preallocated Matrix6X)",
                         [&] { frameJacobian(model, d, fx.frame, ref, fx.J); });
      expectNoAllocation(name, "frameJacobian (into Data::J)", [&] { frameJacobian(model, d, fx.frame, ref, d.J); });
      expectNoAllocation(name, "frameJacobianTimeVariationTimesVelocity", [&] {
        const Motion m = frameJacobianTimeVariationTimesVelocity(model, d, fx.q, fx.v, fx.frame, ref);
        g_sink = const_cast<double*>(m.w.data());
      });
    }
    expectNoAllocation(name, "jacobianCenterOfMass", [&] { jacobianCenterOfMass(model, d, fx.q); });
    expectNoAllocation(name, "centerOfMass(q)", [&] { centerOfMass(model, d, fx.q); });
    expectNoAllocation(name, "centerOfMass(q, v)", [&] { centerOfMass(model, d, fx.q, fx.v); });
    volatile double energy = 0.0;
    expectNoAllocation(name, "kineticEnergy", [&] { energy = kineticEnergy(model, d, fx.q, fx.v); });
    expectNoAllocation(name, "potentialEnergy", [&] { energy = potentialEnergy(model, d, fx.q); });
    (void)energy;
  }
}

TEST(NoAllocation, HybridAlgorithms) {
  for (const auto& [name, hm, scale] : test::hybridModels()) {
    HybridData hd(hm);
    std::mt19937 rng(8);
    const VectorX y = test::randomY(hm, rng, scale);
    const VectorX yd = test::randomVector(hm.m, rng), ydd = test::randomVector(hm.m, rng);
    const VectorX tau_u = test::randomVector(hm.p, rng), tau_y = test::randomVector(hm.m, rng);
    systemState(hm, hd, y, yd, ydd);
    const VectorX u = hd.u, ud = hd.ud, udd = hd.udd;
    Matrix6X Jy(6, hm.m);
    ExternalForces f_ext(hm.tree.nbodies, Force(Vector3(0.1, 0.2, 0.3), Vector3(1.0, -2.0, 3.0)));
    const int frame = static_cast<int>(hm.tree.frames.size()) - 1;
    expectNoAllocation(name, "systemState", [&] { systemState(hm, hd, y, yd, ydd); });
    expectNoAllocation(name, "inverseDynamics", [&] { inverseDynamics(hm, hd, y, yd, ydd, &f_ext); });
    expectNoAllocation(name, "forwardDynamicsIndependent", [&] { forwardDynamicsIndependent(hm, hd, y, yd, tau_y); });
    expectNoAllocation(name, "independentMassMatrix", [&] { independentMassMatrix(hm, hd, y); });
    expectNoAllocation(name, "frameJacobianIndependent",
                       [&] { frameJacobianIndependent(hm, hd, frame, ReferenceFrame::WorldAligned, Jy); });
    expectNoAllocation(name, "inverseStatics", [&] { inverseStatics(hm, hd, y); });
    expectNoAllocation(name, "forwardDynamics", [&] { forwardDynamics(hm, hd, y, yd, tau_u); });
    expectNoAllocation(name, "forwardSystemState", [&] { forwardSystemState(hm, hd, u, ud, udd); });
    expectNoAllocation(name, "actuationMassMatrix", [&] { actuationMassMatrix(hm, hd, y); });
    expectNoAllocation(name, "frameJacobianActuation",
                       [&] { frameJacobianActuation(hm, hd, frame, ReferenceFrame::WorldAligned, Jy); });
  }
}

// The implicit-constraint workspace is built by the first call (expectNoAllocation's warm-up).
TEST(NoAllocation, ImplicitForwardDynamics) {
  for (const auto& [name, hm, scale] : test::hybridModels()) {
    HybridData hd(hm);
    std::mt19937 rng(9);
    const VectorX y = test::randomY(hm, rng, scale);
    const VectorX yd = test::randomVector(hm.m, rng);
    const VectorX tau_u = test::randomVector(hm.p, rng), tau_y = test::randomVector(hm.m, rng);
    ExternalForces f_ext(hm.tree.nbodies, Force(Vector3(0.1, 0.2, 0.3), Vector3(1.0, -2.0, 3.0)));
    expectNoAllocation(name, "forwardDynamicsImplicit", [&] { forwardDynamicsImplicit(hm, hd, y, yd, tau_u, &f_ext); });
    expectNoAllocation(name, "forwardDynamicsImplicitIndependent",
                       [&] { forwardDynamicsImplicitIndependent(hm, hd, y, yd, tau_y); });
    const VectorX q = hd.q, qd = hd.qd, tau = hd.tau;
    expectNoAllocation(name, "forwardDynamicsImplicitTree", [&] { forwardDynamicsImplicitTree(hm, hd, q, qd, tau); });
  }
}

TEST(NoAllocation, ConstraintEmbedding) {
  std::mt19937 tree_rng(3);
  const HybridModel generated = test::loadGenerated(test::randomModuleTree(tree_rng, 8, true), "alloc_module_tree");
  std::vector<std::pair<std::string, const HybridModel*>> models{{"generated_module_tree", &generated}};
  for (const auto& nh : test::hybridModels()) models.emplace_back(nh.name, &nh.model);
  for (const auto& [name, model] : models) {
    const HybridModel& hm = *model;
    HybridData hd(hm);
    std::mt19937 rng(8);
    const VectorX y = test::randomY(hm, rng, 0.3);
    const VectorX yd = test::randomVector(hm.m, rng);
    const VectorX tau_u = test::randomVector(hm.p, rng), tau_y = test::randomVector(hm.m, rng);
    VectorX out(hm.m);
    ExternalForces f_ext(hm.tree.nbodies, Force(Vector3(0.1, 0.2, 0.3), Vector3(1.0, -2.0, 3.0)));
    expectNoAllocation(name, "forwardDynamicsEmbedding",
                       [&] { forwardDynamicsEmbedding(hm, hd, y, yd, tau_u, &f_ext); });
    expectNoAllocation(name, "forwardDynamicsEmbeddingIndependent",
                       [&] { forwardDynamicsEmbeddingIndependent(hm, hd, y, yd, tau_y); });
    expectNoAllocation(name, "applyInverseIndependentMassMatrix",
                       [&] { applyInverseIndependentMassMatrix(hm, hd, y, tau_y, out); });
    bool square = true;
    for (const SubmechanismPtr& mod : hm.modules) square = square && (mod->p() == 0 || mod->p() == mod->m());
    if (square)
      expectNoAllocation(name, "applyInverseActuationMassMatrix",
                         [&] { applyInverseActuationMassMatrix(hm, hd, y, tau_y, out); });
  }
}

// Every analytical module type of the library, each on the smallest bundled model that has it: the
// closure (γ, G, g), its inverse and forward maps and the dynamics built on them allocate nothing.
TEST(NoAllocation, EveryModuleType) {
  const std::vector<std::pair<std::string, std::string>> files{
      {"book/ankle_2sprr1u_table_4_1.urdf", "book/ankle_2sprr1u_table_4_1.yml"},
      {"book/torso_2spu1u_table_4_4.urdf", "book/torso_2spu1u_table_4_4.yml"},
      {"book/ankle_2spu1u_table_4_6.urdf", "book/ankle_2spu1u_table_4_6.yml"},
      {"stewart/stewart_6ups.urdf", "stewart/stewart_6ups.yml"},
      {"stewart_rus/stewart_6rus.urdf", "stewart_rus/stewart_6rus.yml"},
      {"active_ankle/active_ankle.urdf", "active_ankle/active_ankle.yml"},
      {"slider_crank/slider_crank_su.urdf", "slider_crank/slider_crank_su.yml"},
      {"slider_crank/slider_crank_ss.urdf", "slider_crank/slider_crank_ss.yml"},
      {"parallelogram/double_parallelogram.urdf", "parallelogram/double_parallelogram.yml"},
      {"rus3/rus3_wrist.urdf", "rus3/rus3_wrist.yml"},
  };
  std::vector<std::pair<std::string, HybridModel>> models;
  for (const auto& [urdf, yml] : files) {
    models.emplace_back(yml, loadHybridModel(test::modelPath("spindle/" + urdf), test::modelPath("spindle/" + yml)));
  }
  // RH5v2: the 2-SU[RRPR]+1U wrists and the TRANSMISSION modules.
  models.emplace_back("rh5v2_hybrid",
                      loadHybridModel(test::modelPath("arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf"),
                                      test::modelPath("arc-opt-wbc/models/rh5v2/hyrodyn/rh5v2_hybrid.yml")));
  for (const auto& [name, hm] : models) {
    HybridData hd(hm);
    std::mt19937 rng(10);
    const VectorX y = test::randomY(hm, rng, 0.2);
    const VectorX yd = test::randomVector(hm.m, rng);
    const VectorX ydd = test::randomVector(hm.m, rng);
    const VectorX tau_u = test::randomVector(hm.p, rng);
    systemState(hm, hd, y, yd, ydd);
    const VectorX u = hd.u;
    const VectorX ud = hd.ud;
    const VectorX udd = hd.udd;
    expectNoAllocation(name, "systemState", [&] { systemState(hm, hd, y, yd, ydd); });
    expectNoAllocation(name, "forwardSystemState", [&] { forwardSystemState(hm, hd, u, ud, udd); });
    expectNoAllocation(name, "inverseDynamics", [&] { inverseDynamics(hm, hd, y, yd, ydd); });
    expectNoAllocation(name, "forwardDynamics", [&] { forwardDynamics(hm, hd, y, yd, tau_u); });
  }
}

}  // namespace
