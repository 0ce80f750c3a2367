// Reader of the `parallel` section (decomposition and load balance).
#include "reader_detail.hpp"

namespace mpsflow::io_detail
{

void read_parallel(const MapReader& top, ParallelConfig& out)
{
    const MapReader m = top.map("parallel");
    out.decomposition = m.choice("decomposition") == "slab" ? ParallelConfig::Decomposition::slab
                                                            : ParallelConfig::Decomposition::metis;
    out.rebalance_threshold = m.real("rebalance_threshold");
    out.rebalance_check = static_cast<long>(m.integer("rebalance_check"));
    out.ppe_row_weight = static_cast<long>(m.integer("ppe_row_weight"));
    out.reorder_interval = static_cast<long>(m.integer("reorder_interval"));
}

} // namespace mpsflow::io_detail
