// SPDX-License-Identifier: GPL-2.0-or-later
// Our code is built with the ABI of Debian's PCL (cmake/BuildFlags.cmake, P2PVS_PCL_ABI_DEFINITIONS): PCL's library is
// C++14, where pcl::PointCloud allocates with its own operator new (Eigen's, on malloc). Were our C++17 code to see no
// such operator, the pcl::PointCloud deleters it instantiates would free with ::operator delete the clouds PCL's
// library made with malloc (AddressSanitizer's alloc-dealloc-mismatch, in pcl::io::vtk2mesh when a part mesh loads;
// the PartConfig tests under the sanitizer lane catch that one at run time).
#include <gtest/gtest.h>

#include <cstddef>
#include <type_traits>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace
{

template <typename T, typename = void> struct hasOwnOperatorNew : std::false_type {
};
template <typename T>
struct hasOwnOperatorNew<T, std::void_t<decltype(T::operator new (std::size_t{}))>> : std::true_type {
};

} // namespace

TEST(PclAbi, APointCloudAllocatesWithItsOwnOperatorNewAsInPclsLibrary)
{
  EXPECT_EQ(EIGEN_HAS_CXX17_OVERALIGN, 0);
  EXPECT_TRUE(hasOwnOperatorNew<pcl::PointCloud<pcl::PointXYZ>>::value);
  EXPECT_TRUE(hasOwnOperatorNew<pcl::PointCloud<pcl::Normal>>::value);
}
