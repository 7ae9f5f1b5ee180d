#include "tamp/pddl/heuristics/landmark_graph.h"

#include <algorithm>
#include <cstdint>

#include "tamp/pddl/mutex_groups.h"

namespace tamp::pddl {

namespace {

/// A fixed-size set of atoms.
class AtomSet {
 public:
  explicit AtomSet(int atoms = 0) : words_(static_cast<std::size_t>((atoms + 63) / 64), 0) {}
  void set(int a) { words_[static_cast<std::size_t>(a / 64)] |= std::uint64_t{1} << (a % 64); }
  bool test(int a) const { return (words_[static_cast<std::size_t>(a / 64)] >> (a % 64)) & 1u; }
  void unite(const AtomSet& o) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] |= o.words_[i];
  }
  void intersect(const AtomSet& o) {
    for (std::size_t i = 0; i < words_.size(); ++i) words_[i] &= o.words_[i];
  }
  bool operator==(const AtomSet& o) const { return words_ == o.words_; }
  template <class F>
  void forEach(F f) const {
    for (std::size_t w = 0; w < words_.size(); ++w)
      for (std::uint64_t bits = words_[w]; bits != 0; bits &= bits - 1)
        f(static_cast<int>(w * 64) + __builtin_ctzll(bits));
  }

 private:
  std::vector<std::uint64_t> words_;
};

struct RelaxedOperator {
  std::vector<int> precondition;
  std::vector<int> effects;
  int op;
};

std::vector<RelaxedOperator> relaxedOperators(const GroundTask& task) {
  std::vector<RelaxedOperator> r;
  for (int i = 0; i < task.numOperators(); ++i) {
    const Operator& o = task.op(i);
    if (!o.add.empty()) r.push_back({o.precondition, o.add, i});
    for (const ConditionalEffect& e : o.conditional) {
      if (!e.is_add) continue;
      std::vector<int> p = o.precondition;
      p.insert(p.end(), e.condition.begin(), e.condition.end());
      std::sort(p.begin(), p.end());
      p.erase(std::unique(p.begin(), p.end()), p.end());
      r.push_back({std::move(p), {e.atom}, i});
    }
  }
  return r;
}

}  // namespace

LandmarkGraph::LandmarkGraph(const GroundTask& task) : id_of_atom_(task.numAtoms(), -1) {
  const int atoms = task.numAtoms();
  const std::vector<RelaxedOperator> relaxed = relaxedOperators(task);
  std::vector<std::vector<int>> precondition_of(atoms);
  for (int r = 0; r < static_cast<int>(relaxed.size()); ++r)
    for (int p : relaxed[r].precondition) precondition_of[p].push_back(r);

  // Labels: the greatest fixpoint, by a worklist of atoms whose label changed.
  std::vector<AtomSet> label(atoms, AtomSet(atoms));
  std::vector<char> reached(atoms, 0), initial(atoms, 0);
  std::vector<int> work;
  std::vector<char> queued(atoms, 0);
  for (int a : task.initial()) {
    initial[a] = reached[a] = 1;
    label[a].set(a);
  }
  std::vector<int> unsatisfied(relaxed.size());
  auto fire = [&](int r) {
    AtomSet l(atoms);
    for (int p : relaxed[r].precondition) l.unite(label[p]);
    for (int e : relaxed[r].effects) {
      if (initial[e]) continue;  // true from the start: its label stays {e}
      AtomSet next = l;
      if (reached[e]) next.intersect(label[e]);
      next.set(e);
      if (reached[e] && next == label[e]) continue;
      reached[e] = 1;
      label[e] = std::move(next);
      if (!queued[e]) {
        queued[e] = 1;
        work.push_back(e);
      }
    }
  };
  for (int r = 0; r < static_cast<int>(relaxed.size()); ++r) {
    unsatisfied[r] = 0;
    for (int p : relaxed[r].precondition) unsatisfied[r] += reached[p] ? 0 : 1;
  }
  for (int r = 0; r < static_cast<int>(relaxed.size()); ++r)
    if (unsatisfied[r] == 0) fire(r);
  std::vector<char> counted(atoms, 0);  // reached atoms already subtracted from `unsatisfied`
  for (int a : task.initial()) counted[a] = 1;
  while (!work.empty()) {
    const int a = work.back();
    work.pop_back();
    queued[a] = 0;
    const bool first = !counted[a];
    counted[a] = 1;
    for (int r : precondition_of[a]) {
      if (first) --unsatisfied[r];
      if (unsatisfied[r] == 0) fire(r);
    }
  }

  for (int g : task.goal())
    if (!reached[g]) return;  // relaxed-unreachable goal: no landmarks (the task is unsolvable)
  AtomSet all(atoms);
  for (int g : task.goal()) all.unite(label[g]);
  all.forEach([&](int a) {
    id_of_atom_[a] = static_cast<int>(landmarks_.size());
    Landmark l;
    l.atom = a;
    l.true_initially = initial[a] != 0;
    landmarks_.push_back(std::move(l));
  });
  for (int g : task.goal()) landmarks_[id_of_atom_[g]].is_goal = true;
  for (int i = 0; i < task.numOperators(); ++i) {
    const Operator& o = task.op(i);
    auto achieves = [&](int atom) {
      const int id = id_of_atom_[atom];
      if (id >= 0 && (landmarks_[id].achievers.empty() || landmarks_[id].achievers.back() != i))
        landmarks_[id].achievers.push_back(i);
    };
    for (int a : o.add) achieves(a);
    for (const ConditionalEffect& e : o.conditional)
      if (e.is_add) achieves(e.atom);
  }

  // Natural and greedy-necessary orders.
  std::vector<std::vector<int>> achievers_of(atoms);
  for (int r = 0; r < static_cast<int>(relaxed.size()); ++r)
    for (int e : relaxed[r].effects) achievers_of[e].push_back(r);
  for (Landmark& q : landmarks_) {
    label[q.atom].forEach([&](int p) {
      if (p != q.atom && id_of_atom_[p] >= 0) {
        q.natural_parents.push_back(id_of_atom_[p]);
        ++natural_orders_;
      }
    });
  }
  for (int qid = 0; qid < size(); ++qid) {
    const int q = landmarks_[qid].atom;
    if (initial[q]) continue;
    bool any = false;
    AtomSet shared(atoms);
    for (int r : achievers_of[q]) {
      bool possible = unsatisfied[r] == 0;
      for (int p : relaxed[r].precondition) possible = possible && !label[p].test(q);
      if (!possible) continue;  // q ∈ L(r): r cannot be a first achiever of q
      AtomSet pre(atoms);
      for (int p : relaxed[r].precondition) pre.set(p);
      if (any)
        shared.intersect(pre);
      else
        shared = pre;
      any = true;
    }
    if (!any) continue;
    shared.forEach([&](int p) {
      if (p != q && id_of_atom_[p] >= 0) {
        landmarks_[id_of_atom_[p]].greedy_necessary_children.push_back(qid);
        ++gn_orders_;
      }
    });
  }

  // Reasonable orders into goal landmarks: p interferes with goal q.
  std::vector<std::vector<int>> mutex_with(atoms);
  for (const MutexGroup& m : task.mutexGroups())
    for (int a : m.atoms)
      if (id_of_atom_[a] >= 0)
        for (int b : m.atoms)
          if (b != a && id_of_atom_[b] >= 0) mutex_with[a].push_back(b);
  for (int qid = 0; qid < size(); ++qid) {
    if (!landmarks_[qid].is_goal) continue;
    const int q = landmarks_[qid].atom;
    for (int pid = 0; pid < size(); ++pid) {
      if (pid == qid) continue;
      const Landmark& p = landmarks_[pid];
      bool interferes = std::find(mutex_with[p.atom].begin(), mutex_with[p.atom].end(), q) !=
                        mutex_with[p.atom].end();
      if (!interferes && !p.achievers.empty() && !p.true_initially) {
        interferes = true;
        for (int o : p.achievers) {
          const auto& del = task.op(o).del;
          const auto& add = task.op(o).add;
          if (std::find(del.begin(), del.end(), q) == del.end() ||
              std::find(add.begin(), add.end(), q) != add.end()) {
            interferes = false;
            break;
          }
        }
      }
      // Not when q must be true before p anyway (q -> p): the order could never be obeyed.
      const auto& before_p = landmarks_[pid].natural_parents;
      if (interferes && std::find(before_p.begin(), before_p.end(), qid) == before_p.end()) {
        landmarks_[pid].reasonable_children.push_back(qid);
        ++reasonable_orders_;
      }
    }
  }
}

}  // namespace tamp::pddl
