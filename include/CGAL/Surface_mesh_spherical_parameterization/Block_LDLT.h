// Copyright (c) 2026 The Surface_mesh_spherical_parameterization authors.
// This file is part of Surface_mesh_spherical_parameterization, a CGAL-style package.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s) : Surface_mesh_spherical_parameterization developers

#ifndef CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_BLOCK_LDLT_H
#define CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_BLOCK_LDLT_H

/// \file Block_LDLT.h

#include <CGAL/Surface_mesh_spherical_parameterization/internal/parallel_tasks.h>

#include <CGAL/tags.h>

#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#ifdef CGAL_METIS_ENABLED
#include <iostream>  // used by Eigen/MetisSupport
#include <Eigen/MetisSupport>  // includes metis.h
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_spherical_parameterization {

/// \ingroup PkgSphericalParameterizationSolvers
/// \brief a sparse \f$ L D L^T \f$ factorization of a symmetric matrix on 2x2 blocks, with the
/// interface of Eigen's sparse direct solvers (`analyzePattern()`, `factorize()`, `info()`,
/// `solve()`), for `Eigen_pattern_reusing_solver_traits`.
///
/// The analysis pairs each column with the next one when both have the same pattern (the two
/// tangent unknowns of a vertex in the Newton systems); a column left single is padded with an
/// unknown of its own (diagonal 1, no coupling). The blocks are ordered by Eigen's approximate
/// minimum degree ordering, and factored by supernodes (runs of block columns, each the parent
/// of the one before in the elimination tree, stored as dense panels with few explicit zeros),
/// with 2x2 pivots: each panel is updated by its descendants and factored with Eigen's dense
/// matrix products. No pivoting: the factorization fails (`Eigen::NumericalIssue`) on a
/// singular or non-finite pivot block. The lower triangle of the matrix is read. Matrices of at
/// least 10,000 blocks are factored on the threads that `Thread_limit` allows (all cores by
/// default), subtrees of the elimination tree in parallel, with the same result to the bit as
/// on one thread.
///
/// Compiled with METIS (`CGAL_METIS_ENABLED`, which linking `CGAL::METIS_support` defines),
/// block graphs of at least `nested_dissection_blocks()` blocks are ordered by METIS's nested
/// dissection (`Eigen::MetisOrdering`) instead, whose factors of large mesh graphs have less
/// fill (the manual's section on the solver gives the timings).
class Block_LDLT
{
public:
  /// the sparse matrix type
  typedef Eigen::SparseMatrix<double> Matrix;

  /// computes the pairing of the columns, the ordering and the structure of the factor.
  void analyzePattern(const Matrix& matrix)
  {
    const Matrix& A = compressed(matrix);
    m_info = Eigen::Success;
    pair_columns(A);
    // The ordering and the structure of the factor depend only on the graph of the blocks,
    // which stays the same when a block only loses or regains one of its two unknowns.
    if(block_graph(A))
    {
      order_blocks();
      upper_structure();
      symbolic();
      place_edges();
    }
    m_nonzeros = A.nonZeros();
    place_padding();
  }

  /// computes the factor of `A`, which has the pattern last given to `analyzePattern()`.
  void factorize(const Matrix& matrix)
  {
    const Matrix& A = compressed(matrix);
    m_info = Eigen::InvalidInput;  // unless A has the pattern analyzed
    if(m_panel_start.empty() || A.cols() != static_cast<Eigen::Index>(m_block.size()) || A.nonZeros() != m_nonzeros)
      return;
    std::fill(m_panel.begin(), m_panel.begin() + m_panel_start.back(), 0.);
    for(Offset p : m_padding) m_panel[p] = 1;  // the padding unknowns
    if(!scatter(A)) return;
    m_info = numeric() ? Eigen::Success : Eigen::NumericalIssue;
  }

  /// the number of tasks into which the last analysis cut the factorization, for the threads:
  /// subtrees of the elimination tree, each factored whole, and the supernodes above them (0
  /// for matrices of fewer than `parallel_blocks()` blocks, factored on one thread). The tasks
  /// do not depend on the number of threads.
  std::size_t number_of_tasks() const { return m_task_parent.size(); }

  /// factors large matrices on the threads available (see `Thread_limit`).
  Block_LDLT() = default;
  /// the same as the default constructor.
  explicit Block_LDLT(CGAL::Parallel_tag) {}
  /// factors every matrix on one thread (the factor is the same to the bit).
  explicit Block_LDLT(CGAL::Sequential_tag) : m_parallel_blocks((std::numeric_limits<int>::max)()) {}

  /// the number of blocks from which a matrix is factored on several threads; 10,000 by
  /// default, to read or change before `analyzePattern()`.
  int& parallel_blocks() { return m_parallel_blocks; }

  /// the number of blocks from which a block graph is ordered by METIS's nested dissection
  /// instead of AMD, when compiled with METIS; 10,000 by default, to read or change. Nested
  /// dissection orders several times slower than AMD but its factors are cheaper, so it pays on
  /// the large graphs that are factored often; on small graphs both factor alike.
  std::size_t& nested_dissection_blocks() { return m_nested_dissection_blocks; }

  /// true if the last ordering computed was METIS's nested dissection.
  bool nested_dissection() const { return m_nested_dissection; }

  /// `Eigen::Success` if the last analysis and factorization succeeded.
  Eigen::ComputationInfo info() const { return m_info; }

  /// solves `A x = b` with the last factored matrix.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const
  {
    const Index nb = static_cast<Index>(m_first.size());
    const Index ns = static_cast<Index>(m_supernode_start.size()) - 1;
    // `below` is allocated once, at its largest: Eigen's resize() frees the old storage before it
    // allocates the new one, and a std::bad_alloc in between left a pointer that was freed again.
    Index most_below = 0;
    for(Index S = 0; S < ns; ++S) most_below = (std::max)(most_below, rows_below(S));
    Eigen::VectorXd c(2 * Eigen::Index(nb)), below(2 * Eigen::Index(most_below));
    for(Index k = 0; k < nb; ++k)
    {
      const Index J = m_old_block[k];
      c.segment<2>(2 * k) = Eigen::Vector2d(b[m_first[J]], m_second[J] >= 0 ? b[m_second[J]] : 0.);
    }
    // L is unit lower triangular, its panels' diagonal blocks stored as such (see factor_supernode()).
    for(Index S = 0; S < ns; ++S)
    {
      const Panel L = panel(S);
      const Index w = width(S), r = rows_below(S);
      auto x = c.segment(2 * Eigen::Index(m_supernode_start[S]), 2 * w);
      if(w > 1) L.topRows(2 * w).triangularView<Eigen::UnitLower>().solveInPlace(x);
      below.head(2 * r).noalias() = L.bottomRows(2 * r) * x;
      for(Index k = 0; k < r; ++k) c.segment<2>(2 * Eigen::Index(below_row(S, k))) -= below.segment<2>(2 * k);
    }
    for(Index j = 0; j < nb; ++j) c.segment<2>(2 * j) = m_pivot_inverse[j] * c.segment<2>(2 * j);
    for(Index S = ns; S-- > 0;)
    {
      const Panel L = panel(S);
      const Index w = width(S), r = rows_below(S);
      auto x = c.segment(2 * Eigen::Index(m_supernode_start[S]), 2 * w);
      for(Index k = 0; k < r; ++k) below.segment<2>(2 * k) = c.segment<2>(2 * Eigen::Index(below_row(S, k)));
      x.noalias() -= L.bottomRows(2 * r).transpose() * below.head(2 * r);
      if(w > 1) L.topRows(2 * w).triangularView<Eigen::UnitLower>().transpose().solveInPlace(x);
    }
    Eigen::VectorXd x(b.size());
    for(Index k = 0; k < nb; ++k)
    {
      const Index J = m_old_block[k];
      x[m_first[J]] = c[2 * k];
      if(m_second[J] >= 0) x[m_second[J]] = c[2 * k + 1];
    }
    return x;
  }

private:
  typedef int Index;            // of columns, blocks and entries, as in Eigen::SparseMatrix<double>
  typedef std::ptrdiff_t Offset;  // of the entries of the panels
  typedef std::vector<Eigen::Matrix2d, Eigen::aligned_allocator<Eigen::Matrix2d> > Blocks;
  typedef Eigen::Map<Eigen::MatrixXd> Panel;  // of a supernode: its columns, rows and rows below

  // A itself if its storage is compressed (CGAL::Eigen_sparse_matrix gives such), else a
  // compressed copy: the entries are addressed by their index in the compressed arrays.
  const Matrix& compressed(const Matrix& A)
  {
    if(A.isCompressed()) return A;
    m_compressed = A;
    m_compressed.makeCompressed();
    return m_compressed;
  }

  // Block J holds the columns m_first[J] and m_second[J] (-1: padding); m_block[c] is the
  // block of column c and m_slot[c] its place (0 or 1) in it.
  void pair_columns(const Matrix& A)
  {
    const Index m = static_cast<Index>(A.cols());
    m_first.clear();
    m_second.clear();
    m_block.assign(m, 0);
    m_slot.assign(m, 0);
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    // The sorted patterns of columns c and d agree outside the rows c and d.
    auto same_pattern = [&](Index c, Index d) {
      Index p = outer[c], q = outer[d];
      const Index pe = outer[c + 1], qe = outer[d + 1];
      for(;;)
      {
        while(p < pe && (inner[p] == c || inner[p] == d)) ++p;
        while(q < qe && (inner[q] == c || inner[q] == d)) ++q;
        if(p == pe || q == qe) return p == pe && q == qe;
        if(inner[p] != inner[q]) return false;
        ++p;
        ++q;
      }
    };
    for(Index c = 0; c < m; ++c)
    {
      m_block[c] = static_cast<Index>(m_first.size());
      m_first.push_back(c);
      if(c + 1 < m && same_pattern(c, c + 1))
      {
        m_second.push_back(c + 1);
        m_block[c + 1] = m_block[c];
        m_slot[c + 1] = 1;
        ++c;
      }
      else
        m_second.push_back(-1);
    }
  }

  // The graph of the blocks (m_graph_start, m_graph_rows: sorted columns, with the diagonal),
  // symmetric whichever triangles A stores; returns true if it differs from the one before.
  // The blocks met in the columns of each block (once each, by a mark), then those lists
  // merged with their transposes. Where a block only loses or regains one of its two unknowns
  // (the gauge vertex of Newton systems that drop its unknown), the graph stays as it was: the
  // analysis then only pairs the columns, builds this graph to compare it and places the
  // padding.
  bool block_graph(const Matrix& A)
  {
    const Index nb = static_cast<Index>(m_first.size());
    std::vector<Index> mark(nb, -1), seen_start(nb + 1, 0), seen;
    seen.reserve(std::size_t(A.nonZeros()) / 2 + std::size_t(nb));
    for(Index J = 0; J < nb; ++J)
    {
      mark[J] = J;
      seen.push_back(J);
      for(Index c : {m_first[J], m_second[J]})
        if(c >= 0)
          for(Matrix::InnerIterator it(A, c); it; ++it)
          {
            const Index I = m_block[it.row()];
            if(mark[I] != J)
            {
              mark[I] = J;
              seen.push_back(I);
            }
          }
      seen_start[J + 1] = static_cast<Index>(seen.size());
      std::sort(seen.begin() + seen_start[J], seen.end());
    }
    // The transposed lists, sorted as they are filled (J increasing).
    std::vector<Index> transposed_start(nb + 1, 0), transposed(seen.size());
    for(Index I : seen) ++transposed_start[I + 1];
    for(Index J = 0; J < nb; ++J) transposed_start[J + 1] += transposed_start[J];
    std::vector<Index> fill(transposed_start.begin(), transposed_start.end() - 1);
    for(Index J = 0; J < nb; ++J)
      for(Index p = seen_start[J]; p < seen_start[J + 1]; ++p) transposed[fill[seen[p]]++] = J;
    std::vector<Index> start(nb + 1, 0), rows;
    rows.reserve(seen.size());
    for(Index J = 0; J < nb; ++J)
    {
      std::set_union(seen.begin() + seen_start[J], seen.begin() + seen_start[J + 1],
                     transposed.begin() + transposed_start[J], transposed.begin() + transposed_start[J + 1],
                     std::back_inserter(rows));
      start[J + 1] = static_cast<Index>(rows.size());
    }
    if(start == m_graph_start && rows == m_graph_rows) return false;
    m_graph_start.swap(start);
    m_graph_rows.swap(rows);
    return true;
  }

  // The ordering of the block graph, approximate minimum degree or nested dissection (see
  // nested_dissection_blocks()): block J is the m_new_block[J]-th.
  void order_blocks()
  {
    const Index nb = static_cast<Index>(m_first.size());
    Matrix G(nb, nb);
    G.resizeNonZeros(static_cast<Index>(m_graph_rows.size()));
    std::copy(m_graph_start.begin(), m_graph_start.end(), G.outerIndexPtr());
    std::copy(m_graph_rows.begin(), m_graph_rows.end(), G.innerIndexPtr());
    std::fill(G.valuePtr(), G.valuePtr() + G.nonZeros(), 1.);
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse(nb);
    m_nested_dissection = false;
#ifdef CGAL_METIS_ENABLED
    if(nb > 0 && std::size_t(nb) >= m_nested_dissection_blocks)
    {
      // Eigen's wrapper fills the whole permutation, or leaves it as it was if METIS reports
      // an error: then the -1 left in it hand the ordering to AMD.
      inverse.indices().setConstant(-1);
      Eigen::MetisOrdering<int>()(G, inverse);
      m_nested_dissection = inverse.indices().minCoeff() >= 0;
    }
#endif
    if(nb > 0 && !m_nested_dissection) Eigen::AMDOrdering<int>()(G, inverse);
    m_old_block.assign(inverse.indices().data(), inverse.indices().data() + nb);
    m_new_block.assign(nb, 0);
    for(Index k = 0; k < nb; ++k) m_new_block[m_old_block[k]] = k;
  }

  // The strict upper blocks of the ordered matrix, by columns (m_upper_start, m_upper_rows,
  // sorted).
  void upper_structure()
  {
    const Index nb = static_cast<Index>(m_first.size());
    m_upper_start.assign(nb + 1, 0);
    m_upper_rows.clear();
    for(Index j = 0; j < nb; ++j)
    {
      const Index J = m_old_block[j];
      for(Index p = m_graph_start[J]; p < m_graph_start[J + 1]; ++p)
        if(m_new_block[m_graph_rows[p]] < j) m_upper_rows.push_back(m_new_block[m_graph_rows[p]]);
      m_upper_start[j + 1] = static_cast<Index>(m_upper_rows.size());
      std::sort(m_upper_rows.begin() + m_upper_start[j], m_upper_rows.end());
    }
  }

  // For each entry (I, J) of the block graph, where the panels hold the entries of A whose
  // rows are in block I and columns in block J: entry (slot a, slot b) of the pair is at
  // m_edge_base + a + b h if the panel holds the block (I, J) (h = m_edge_height > 0, the
  // panel's height), at m_edge_base + a |h| + b if it holds the transposed block (J, I), h < 0.
  void place_edges()
  {
    const Index nb = static_cast<Index>(m_first.size()), ns = static_cast<Index>(m_supernode_start.size()) - 1;
    m_edge_base.resize(m_graph_rows.size());
    m_edge_height.resize(m_graph_rows.size());
    std::vector<Index> place(nb, 0);
    for(Index S = 0; S < ns; ++S)
    {
      place_rows(S, place);
      const Index height = 2 * (width(S) + rows_below(S));
      for(Index j = m_supernode_start[S]; j < m_supernode_start[S + 1]; ++j)
      {
        const Index J = m_old_block[j];
        for(Index p = m_graph_start[J]; p < m_graph_start[J + 1]; ++p)
        {
          const Index i = m_new_block[m_graph_rows[p]];
          if(i < j) continue;
          m_edge_base[p] = address(S, place[i], j, 0, 0);
          m_edge_height[p] = height;
        }
      }
    }
    for(Index J = 0; J < nb; ++J)
      for(Index p = m_graph_start[J]; p < m_graph_start[J + 1]; ++p)
      {
        const Index I = m_graph_rows[p];
        if(m_new_block[I] >= m_new_block[J]) continue;
        // The graph is symmetric: (J, I) is in column I.
        const Index q = static_cast<Index>(std::lower_bound(m_graph_rows.begin() + m_graph_start[I],
                                                            m_graph_rows.begin() + m_graph_start[I + 1], J)
                                           - m_graph_rows.begin());
        m_edge_base[p] = m_edge_base[q];
        m_edge_height[p] = -m_edge_height[q];
      }
  }

  // The diagonals of the padding unknowns in the panels (m_padding).
  void place_padding()
  {
    m_padding.clear();
    for(Index k = 0; k < static_cast<Index>(m_first.size()); ++k)
      if(m_second[m_old_block[k]] < 0)
        m_padding.push_back(address(m_supernode[k], k - m_supernode_start[m_supernode[k]], k, 1, 1));
  }

  // Writes the entries of the lower triangle of A into the panels, those off the diagonal of a
  // diagonal block also at the mirror place. The rows of a column and the blocks of a column of
  // the graph are both increasing, so one pass finds each entry's place. Returns false if an
  // entry is not in the graph analyzed.
  bool scatter(const Matrix& A)
  {
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const double* v = A.valuePtr();
    for(Index c = 0; c < static_cast<Index>(m_block.size()); ++c)
    {
      const Index J = m_block[c], b = m_slot[c], end = m_graph_start[J + 1];
      Index p = m_graph_start[J];
      for(Index q = outer[c]; q < outer[c + 1]; ++q)
      {
        const Index r = inner[q];
        if(r < c) continue;  // the lower triangle is read
        const Index I = m_block[r], a = m_slot[r];
        while(p < end && m_graph_rows[p] < I) ++p;
        if(p == end || m_graph_rows[p] != I) return false;
        const Offset base = m_edge_base[p], h = m_edge_height[p];
        m_panel[h > 0 ? base + a + b * h : base - a * h + b] = v[q];
        if(I == J && r != c) m_panel[base + b + a * h] = v[q];
      }
    }
    return true;
  }

  // Calls f(i, k) for every entry (k, i), i < k, of the factor, row by row: the columns that
  // the upper entries of column k reach in the elimination tree, which f may extend (m_parent
  // is read after each call).
  template <typename F>
  void for_each_factor_entry(F f) const
  {
    const Index nb = static_cast<Index>(m_first.size());
    std::vector<Index> tag(nb);
    for(Index k = 0; k < nb; ++k)
    {
      tag[k] = k;
      for(Index p = m_upper_start[k]; p < m_upper_start[k + 1]; ++p)
        for(Index i = m_upper_rows[p]; tag[i] != k; i = m_parent[i])
        {
          tag[i] = k;
          f(i, k);
        }
    }
  }

  // Elimination tree and column counts of the factor (as in Eigen's SimplicialCholesky).
  void symbolic()
  {
    const Index nb = static_cast<Index>(m_first.size());
    m_parent.assign(nb, -1);
    m_col_count.assign(nb, 0);
    for_each_factor_entry([&](Index i, Index k) {
      if(m_parent[i] == -1) m_parent[i] = k;
      ++m_col_count[i];
    });
    m_pivot.resize(nb);
    m_pivot_inverse.resize(nb);
    supernodes();
    schedule();
  }

  // Supernodes: runs of columns j, j + 1, ... in which each column's parent is the next. Each is
  // stored as a dense panel (column-major): its columns, on its own rows and on the rows below
  // its last column, which hold every row below of the others.
  // Where the structures do not nest, the panel holds zeros: a run is extended while they are
  // few (relaxed supernodes), which makes fewer and wider panels. Also the updates each panel
  // receives from its descendants.
  void supernodes()
  {
    const Index nb = static_cast<Index>(m_first.size());
    m_supernode_start.clear();
    m_supernode.assign(nb, 0);
    double nonzeros = 0;  // of the run's columns below their diagonals
    for(Index j = 0; j < nb; ++j)
    {
      bool extend = j > 0 && m_parent[j - 1] == j;
      if(extend)
      {
        const double w = double(j - m_supernode_start.back() + 1);
        const double entries = w * (w - 1) / 2 + w * double(m_col_count[j]);
        const double zeros = (entries - nonzeros - double(m_col_count[j])) / entries;
        extend = zeros <= (w <= 4 ? 0.8 : w <= 16 ? 0.1 : 0.05);
      }
      if(!extend)
      {
        m_supernode_start.push_back(j);
        nonzeros = 0;
      }
      nonzeros += double(m_col_count[j]);
      m_supernode[j] = static_cast<Index>(m_supernode_start.size()) - 1;
    }
    const Index ns = static_cast<Index>(m_supernode_start.size());
    m_supernode_start.push_back(nb);
    m_below_start.assign(ns + 1, 0);
    for(Index S = 0; S < ns; ++S) m_below_start[S + 1] = m_below_start[S] + m_col_count[m_supernode_start[S + 1] - 1];
    m_below_rows.resize(m_below_start[ns]);
    // The rows of each last column, in increasing order.
    std::vector<Offset> fill(m_below_start.begin(), m_below_start.end() - 1);
    for_each_factor_entry([&](Index i, Index k) {
      if(i + 1 == m_supernode_start[m_supernode[i] + 1]) m_below_rows[fill[m_supernode[i]]++] = k;
    });
    m_panel_start.assign(ns + 1, 0);
    for(Index S = 0; S < ns; ++S)
      m_panel_start[S + 1] = m_panel_start[S] + 4 * Offset(width(S)) * Offset(width(S) + rows_below(S));
    // Zeroed by factorize(), so not copied. The panels grow by a sixteenth more than needed:
    // freezing vertices often adds a little fill, and each regrowth would write the whole
    // storage once more.
    if(m_panel.size() < std::size_t(m_panel_start[ns]))
    {
      std::vector<double>().swap(m_panel);
      m_panel.resize(std::size_t(m_panel_start[ns]) + std::size_t(m_panel_start[ns]) / 16);
    }
    // Supernode D updates S with its rows in S, a run of its rows below (first, last).
    std::vector<Update> updates;
    for(Index D = 0; D < ns; ++D)
      for(Index k = 0; k < rows_below(D);)
      {
        const Index S = m_supernode[below_row(D, k)], first = k;
        while(k < rows_below(D) && m_supernode[below_row(D, k)] == S) ++k;
        updates.push_back(Update{D, first, k});
      }
    m_update_start.assign(ns + 1, 0);
    for(const Update& u : updates) ++m_update_start[m_supernode[below_row(u.source, u.first)] + 1];
    for(Index S = 0; S < ns; ++S) m_update_start[S + 1] += m_update_start[S];
    m_updates.resize(updates.size());
    std::vector<Offset> next(m_update_start.begin(), m_update_start.end() - 1);
    for(const Update& u : updates) m_updates[next[m_supernode[below_row(u.source, u.first)]]++] = u;  // by source
  }

  // Cuts the factorization into tasks for the threads (see numeric()): the largest subtrees of
  // the supernodes' elimination tree that have at most 1 / task_pieces of the work, each
  // factored whole, and every supernode above them alone, after the tasks below it. The work
  // of a column is taken as the square of its count. A supernode only reads its descendants,
  // done before it whatever the thread, so the factor does not depend on the threads.
  void schedule()
  {
    m_task_parent.clear();
    m_task_start.clear();
    m_task_supernodes.clear();
    const Index ns = static_cast<Index>(m_supernode_start.size()) - 1;
    if(Index(m_first.size()) < m_parallel_blocks || ns < 2) return;
    std::vector<Index> parent(ns, -1);
    std::vector<double> subtree(ns, 0);
    double total = 0;
    for(Index S = 0; S < ns; ++S)  // a parent comes after its children
    {
      for(Index j = m_supernode_start[S]; j < m_supernode_start[S + 1]; ++j)
        subtree[S] += double(m_col_count[j] + 1) * double(m_col_count[j] + 1);
      const Index above = m_parent[m_supernode_start[S + 1] - 1];
      if(above >= 0)
      {
        parent[S] = m_supernode[above];
        subtree[parent[S]] += subtree[S];
      }
      else
        total += subtree[S];
    }
    // Tasks numbered from the roots down, then reversed so that each comes after its children.
    auto whole = [&](Index S) { return subtree[S] <= total / task_pieces; };
    std::vector<Index> task(ns);
    Index tasks = 0;
    for(Index S = ns; S-- > 0;)
      task[S] = whole(S) && parent[S] >= 0 && whole(parent[S]) ? task[parent[S]] : tasks++;
    m_task_parent.assign(std::size_t(tasks), -1);
    m_task_start.assign(std::size_t(tasks) + 1, 0);
    for(Index& t : task) t = tasks - 1 - t;
    for(Index S = 0; S < ns; ++S)
    {
      ++m_task_start[std::size_t(task[S]) + 1];
      if(parent[S] >= 0 && task[parent[S]] != task[S]) m_task_parent[std::size_t(task[S])] = task[parent[S]];
    }
    for(Index t = 0; t < tasks; ++t) m_task_start[std::size_t(t) + 1] += m_task_start[std::size_t(t)];
    m_task_supernodes.resize(std::size_t(ns));
    std::vector<std::size_t> fill(m_task_start.begin(), m_task_start.end() - 1);
    for(Index S = 0; S < ns; ++S) m_task_supernodes[fill[std::size_t(task[S])]++] = S;
  }

  Index width(Index S) const { return m_supernode_start[S + 1] - m_supernode_start[S]; }
  Index rows_below(Index S) const { return static_cast<Index>(m_below_start[S + 1] - m_below_start[S]); }
  Index below_row(Index S, Index k) const { return m_below_rows[m_below_start[S] + k]; }

  // place[i]: the block row of row i in the panel of S, for the rows of S and below it.
  void place_rows(Index S, std::vector<Index>& place) const
  {
    const Index first = m_supernode_start[S], w = width(S);
    for(Index k = 0; k < w; ++k) place[first + k] = k;
    for(Index k = 0; k < rows_below(S); ++k) place[below_row(S, k)] = w + k;
  }

  // The panel of supernode S: 2 (width + rows below) rows, 2 width columns.
  Panel panel(Index S) const
  {
    double* start = const_cast<double*>(m_panel.data()) + m_panel_start[S];
    return Panel(start, 2 * Eigen::Index(width(S) + rows_below(S)), 2 * Eigen::Index(width(S)));
  }

  // The place of entry (a, b) of block (i, j), i >= j, in the panel of S, which holds column j
  // and has block row i at `row`.
  Offset address(Index S, Index row, Index j, Index a, Index b) const
  {
    const Offset height = 2 * Offset(width(S) + rows_below(S));
    return m_panel_start[S] + (2 * Offset(j - m_supernode_start[S]) + b) * height + 2 * Offset(row) + a;
  }

  // Work space of one thread of the numeric factorization: the place of each row in the panel
  // being factored, and matrices whose storage only grows.
  struct Workspace
  {
    std::vector<Index> place;
    std::vector<double> storage[3];
    explicit Workspace(Index nb) : place(nb, 0) {}
    Panel matrix(int k, Eigen::Index rows, Eigen::Index cols)
    {
      if(storage[k].size() < std::size_t(rows * cols)) storage[k].resize(rows * cols);
      return Panel(storage[k].data(), rows, cols);
    }
  };

  // Supernode S: the updates by its descendants, then its dense factorization.
  bool factor_supernode(Index S, Workspace& ws)
  {
    update_panel(S, ws);
    return factor_dense(S, ws);
  }

  // Minus L(rows from first, D) D_D L(rows in S, D)^T for each descendant D that updates S, on
  // the block lower triangle of S's panel.
  void update_panel(Index S, Workspace& ws)
  {
    const Index run = 16;
    Panel P = panel(S);
    const Index first = m_supernode_start[S];
    place_rows(S, ws.place);
    for(Offset u = m_update_start[S]; u < m_update_start[S + 1]; ++u)
    {
      const Update& update = m_updates[u];
      const Index D = update.source, wd = width(D), n1 = rows_below(D) - update.first, n2 = update.last - update.first;
      const Panel L = panel(D);
      const auto rows = L.middleRows(2 * Eigen::Index(wd + update.first), 2 * Eigen::Index(n1));
      const Index* row = m_below_rows.data() + m_below_start[D] + update.first;  // n1 rows
      Panel scaled = ws.matrix(0, 2 * n2, 2 * wd);
      for(Index c = 0; c < wd; ++c)
        scaled.middleCols<2>(2 * c).noalias() =
          rows.topRows(2 * n2).middleCols<2>(2 * c).lazyProduct(m_pivot[m_supernode_start[D] + c]);
      if(wd <= 4)
      {
        // Narrow sources (most of them): 2x2 blocks, without the overhead of a matrix product.
        for(Index b = 0; b < n2; ++b)
          for(Index a = b; a < n1; ++a)
          {
            Eigen::Matrix2d sum = rows.block<2, 2>(2 * a, 0) * scaled.block<2, 2>(2 * b, 0).transpose();
            for(Index c = 1; c < wd; ++c)
              sum.noalias() += rows.block<2, 2>(2 * a, 2 * c) * scaled.block<2, 2>(2 * b, 2 * c).transpose();
            P.block<2, 2>(2 * Eigen::Index(ws.place[row[a]]), 2 * Eigen::Index(row[b] - first)) -= sum;
          }
        continue;
      }
      // Wide sources: products of runs of target columns, each on the rows from its first.
      for(Index b0 = 0; b0 < n2; b0 += run)
      {
        const Index b1 = (std::min)(n2, b0 + run);
        Panel product = ws.matrix(1, 2 * (n1 - b0), 2 * (b1 - b0));
        product.setZero();
        for(Index c = 0; c < wd; c += run)
        {
          const Index m = (std::min)(run, wd - c);
          product.noalias() += rows.block(2 * b0, 2 * c, 2 * (n1 - b0), 2 * m)
                               * scaled.block(2 * b0, 2 * c, 2 * (b1 - b0), 2 * m).transpose();
        }
        for(Index b = b0; b < b1; ++b)
          for(Index a = b; a < n1; ++a)
            P.block<2, 2>(2 * Eigen::Index(ws.place[row[a]]), 2 * Eigen::Index(row[b] - first)) -=
              product.block<2, 2>(2 * (a - b0), 2 * (b - b0));
      }
    }
  }

  // The dense factorization of S's updated panel, column by column within runs of `run`
  // columns, each run followed by one product for the columns after it. Products have at most
  // 2 `run` terms, fewer than a cache block of Eigen's matrix product, so that the sums do not
  // depend on the cache sizes of the machine.
  bool factor_dense(Index S, Workspace& ws)
  {
    const Index run = 16;
    Panel P = panel(S);
    const Index first = m_supernode_start[S], w = width(S);
    const Eigen::Index height = P.rows();
    for(Index c0 = 0; c0 < w; c0 += run)
    {
      const Index c1 = (std::min)(w, c0 + run);
      for(Index c = c0; c < c1; ++c)
      {
        Eigen::Matrix2d d = P.block<2, 2>(2 * c, 2 * c);
        d = 0.5 * (d + d.transpose()).eval();
        const double det = d(0, 0) * d(1, 1) - d(0, 1) * d(1, 0);
        if(!(std::isfinite(det) && det != 0)) return false;
        m_pivot[first + c] = d;
        m_pivot_inverse[first + c] << d(1, 1) / det, -d(0, 1) / det, -d(1, 0) / det, d(0, 0) / det;
        P(2 * c + 1, 2 * c) = 0;  // the diagonal block of L is the identity
        // The column below the diagonal: A-values (L D) kept for the run's next columns, then L.
        const Eigen::Index below = height - 2 * c - 2;
        Panel column = ws.matrix(2, below, 2);
        column = P.block(2 * c + 2, 2 * c, below, 2);
        P.block(2 * c + 2, 2 * c, below, 2).noalias() = column.lazyProduct(m_pivot_inverse[first + c]);
        for(Index e = c + 1; e < c1; ++e)
          P.block(2 * e, 2 * e, height - 2 * e, 2).noalias() -=
            P.block(2 * e, 2 * c, height - 2 * e, 2).lazyProduct(column.middleRows<2>(2 * (e - c - 1)).transpose());
      }
      if(c1 == w) break;
      // The columns after the run, minus L(rows from c1, run) D_run L(c1 .. w, run)^T, by runs
      // of columns, each on the rows from its first.
      Panel scaled = ws.matrix(0, 2 * (w - c1), 2 * (c1 - c0));
      for(Index c = c0; c < c1; ++c)
        scaled.middleCols<2>(2 * (c - c0)).noalias() =
          P.block(2 * c1, 2 * c, 2 * (w - c1), 2).lazyProduct(m_pivot[first + c]);
      for(Index e0 = c1; e0 < w; e0 += run)
      {
        const Index e1 = (std::min)(w, e0 + run);
        P.block(2 * e0, 2 * e0, height - 2 * e0, 2 * (e1 - e0)).noalias() -=
          P.block(2 * e0, 2 * c0, height - 2 * e0, 2 * (c1 - c0))
          * scaled.middleRows(2 * (e0 - c1), 2 * (e1 - e0)).transpose();
      }
    }
    return true;
  }

  // The factor: the supernodes in order on one thread, or the tasks of schedule() on the
  // threads available. Each supernode is computed from its own entries and its descendants, in
  // the same order whatever the thread, so the factor is the same to the bit on any number.
  bool numeric()
  {
    const Index nb = static_cast<Index>(m_first.size());
    const int threads = m_task_parent.empty() ? 1 : internal::available_threads();  // see schedule()
    if(threads == 1)
    {
      Workspace ws(nb);
      for(Index S = 0; S + 1 < static_cast<Index>(m_supernode_start.size()); ++S)
        if(!factor_supernode(S, ws)) return false;
      return true;
    }
    const std::vector<Workspace>::size_type workers = std::size_t(threads);
    std::vector<Workspace> ws(workers, Workspace(nb));
    return internal::run_task_tree(m_task_parent, threads, [&](std::size_t t, int worker) {
      for(std::size_t k = m_task_start[t]; k < m_task_start[t + 1]; ++k)
        if(!factor_supernode(m_task_supernodes[k], ws[std::size_t(worker)])) return false;
      return true;
    });
  }

  struct Update { Index source, first, last; };  // rows first .. last - 1 below the source

  Eigen::ComputationInfo m_info = Eigen::InvalidInput;
  Matrix m_compressed;
  std::vector<Index> m_first, m_second, m_block, m_slot, m_old_block, m_new_block;
  std::vector<Index> m_graph_start, m_graph_rows, m_upper_start, m_upper_rows;
  Eigen::Index m_nonzeros = 0;                           // of the matrix analyzed
  std::vector<Offset> m_edge_base;                       // see place_edges()
  std::vector<Index> m_edge_height;
  std::vector<Offset> m_padding;                         // of the diagonals of padding unknowns
  std::vector<Index> m_parent, m_col_count;
  std::vector<Index> m_supernode_start, m_supernode, m_below_rows;
  std::vector<Offset> m_below_start, m_panel_start, m_update_start;
  std::vector<Update> m_updates;                         // by target supernode
  std::vector<std::ptrdiff_t> m_task_parent;             // see schedule()
  std::vector<std::size_t> m_task_start;
  std::vector<Index> m_task_supernodes;
  std::vector<double> m_panel;
  // Smaller matrices are factored on one thread: their tasks would take less than starting threads.
  Index m_parallel_blocks = 10000;
  // The subtrees of the tasks have at most 1 / task_pieces of the work: enough tasks for many
  // threads, few enough that handing them out costs nothing measurable.
  static constexpr double task_pieces = 256;
  std::size_t m_nested_dissection_blocks = 10000;
  bool m_nested_dissection = false;
  Blocks m_pivot, m_pivot_inverse;
};

} // namespace Surface_mesh_spherical_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_SPHERICAL_PARAMETERIZATION_BLOCK_LDLT_H
