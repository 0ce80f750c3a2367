// build_ppe_rows for any input (periodic images, asymmetric lists): the columns of every row
// are ordered by two stable counting sorts, (1) the entries of every row in neighbour order,
// (2) grouped by column, (3) back by row, which leaves each row's columns increasing, so that
// duplicate columns (images of one particle) are adjacent and merged there.
#include <cstddef>

#include "mpsflow/core/vector_growth.hpp"
#include "ppe_rows_detail.hpp"

namespace mpsflow::ppe_rows_detail {

namespace {

/// Pass 1: the entries of every row in neighbour order (compact columns, duplicates kept)
/// and the number of entries per column. "" or an error message.
std::string gather_rows(const RowScan& scan, const Columns& columns, PpeRows& rows,
                        PpeRowsScratch& s)
{
    const auto n_rows = static_cast<std::size_t>(rows.n_rows);
    std::size_t bound = n_rows;
    for (const LocalIndex i : rows.owner)
        bound += static_cast<std::size_t>(scan.list.offset[static_cast<std::size_t>(i) + 1] -
                                          scan.list.offset[static_cast<std::size_t>(i)]);
    ensure_size(s.row_column, bound);
    ensure_size(s.row_value, bound);
    s.row_offset.resize(n_rows + 1);
    s.column_offset.assign(n_rows + s.ghost_columns.size() + 1, 0);
    std::int32_t* column = s.row_column.data();
    Real* value = s.row_value.data();
    std::int64_t* count = s.column_offset.data() + 1;
    std::size_t k = 0;
    s.row_offset[0] = 0;
    for (std::size_t r = 0; r < n_rows; ++r) {
        const std::int32_t own = columns.below + static_cast<std::int32_t>(r);
        Real diagonal = 0;
        const std::string error = scan_row(scan, rows, r, own, diagonal, [&](std::int32_t cj, Real v) {
            column[k] = cj;
            value[k++] = v;
            ++count[cj];
        });
        if (!error.empty()) return error;
        column[k] = own;
        value[k++] = diagonal;
        ++count[own];
        s.row_offset[r + 1] = static_cast<std::int64_t>(k);
    }
    return "";
}

/// Pass 2: the entries grouped by column, rows increasing within a column.
void group_by_column(std::size_t n_rows, PpeRowsScratch& s)
{
    const std::size_t n_columns = s.column_offset.size() - 1;
    for (std::size_t col = 0; col < n_columns; ++col)
        s.column_offset[col + 1] += s.column_offset[col];
    const auto n_entries = static_cast<std::size_t>(s.row_offset[n_rows]);
    ensure_size(s.column_row, n_entries);
    ensure_size(s.column_value, n_entries);
    s.cursor.assign(s.column_offset.begin(), s.column_offset.end() - 1);
    for (std::size_t r = 0; r < n_rows; ++r)
        for (auto e = static_cast<std::size_t>(s.row_offset[r]);
             e < static_cast<std::size_t>(s.row_offset[r + 1]); ++e) {
            const auto col = static_cast<std::size_t>(s.row_column[e]);
            const auto pos = static_cast<std::size_t>(s.cursor[col]++);
            s.column_row[pos] = static_cast<std::int32_t>(r);
            s.column_value[pos] = s.row_value[e];
        }
}

/// Pass 3: back to rows with increasing global columns, merging duplicate columns (adjacent
/// now), closing the gaps the merges leave and counting the block / off-block entries.
void order_rows(const Columns& columns, PpeRows& rows, PpeRowsScratch& s)
{
    const auto n_rows = static_cast<std::size_t>(rows.n_rows);
    const auto n_entries = static_cast<std::size_t>(s.row_offset[n_rows]);
    resize_for_overwrite(rows.column, n_entries);
    resize_for_overwrite(rows.value, n_entries);
    s.cursor.assign(s.row_offset.begin(), s.row_offset.end() - 1);
    const std::size_t n_columns = s.column_offset.size() - 1;
    for (std::size_t col = 0; col < n_columns; ++col) {
        const std::int64_t global = columns.global(col, rows, s.ghost_columns);
        for (auto e = static_cast<std::size_t>(s.column_offset[col]);
             e < static_cast<std::size_t>(s.column_offset[col + 1]); ++e) {
            const auto r = static_cast<std::size_t>(s.column_row[e]);
            const auto pos = static_cast<std::size_t>(s.cursor[r]);
            if (pos > static_cast<std::size_t>(s.row_offset[r]) && rows.column[pos - 1] == global) {
                rows.value[pos - 1] += s.column_value[e]; // images of one particle
                continue;
            }
            rows.column[pos] = global;
            rows.value[pos] = s.column_value[e];
            s.cursor[r] = static_cast<std::int64_t>(pos + 1);
        }
    }
    const std::int64_t first = rows.first_row, last = rows.first_row + rows.n_rows;
    rows.offset.resize(n_rows + 1);
    rows.offset[0] = 0;
    rows.n_diagonal.resize(n_rows);
    rows.n_off_diagonal.resize(n_rows);
    std::size_t out = 0;
    for (std::size_t r = 0; r < n_rows; ++r) {
        std::int32_t n_block = 0, n_other = 0;
        for (auto e = static_cast<std::size_t>(s.row_offset[r]);
             e < static_cast<std::size_t>(s.cursor[r]); ++e, ++out) {
            rows.column[out] = rows.column[e];
            rows.value[out] = rows.value[e];
            ++(rows.column[out] >= first && rows.column[out] < last ? n_block : n_other);
        }
        rows.offset[r + 1] = static_cast<std::int64_t>(out);
        rows.n_diagonal[r] = n_block;
        rows.n_off_diagonal[r] = n_other;
    }
    rows.column.resize(out);
    rows.value.resize(out);
}

} // namespace

std::string build_rows_sorted(const RowScan& scan, const Columns& columns, PpeRows& rows,
                              PpeRowsScratch& s)
{
    if (std::string error = gather_rows(scan, columns, rows, s); !error.empty()) return error;
    group_by_column(static_cast<std::size_t>(rows.n_rows), s);
    order_rows(columns, rows, s);
    return "";
}

} // namespace mpsflow::ppe_rows_detail
