#pragma once

/** \file symmetry_editor.h  Simultaneous editing of symmetric instances (thesis ch. 2.9.1): an
  * edit made on one instance, or on the urshape of its set, is carried to every instance of
  * the set through the transforms f_j f_i^-1 (or f_j). */

#include <pcl_symmetry/common/symmetry_set.h>
#include <pcl_symmetry/features/point_kdtree.h>
#include <pcl_symmetry/filters/exports.h>

#include <pcl/memory.h>
#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <utility>
#include <vector>

namespace pcl_symmetry {

/** \brief The kinds of edit SymmetryEditor applies. */
enum class EditKind
{
  color,        ///< r g b set (point types with colour)
  label,        ///< label set (point types with a label field)
  displacement, ///< x y z moved (a rigid offset of a region, or a displacement field)
  deletion      ///< points marked deleted (they stay in the cloud, see getKeptIndices ())
};

/** \brief Where the user made an edit: on one instance (by global instance id), or on the
  * urshape of an instance set (by set id; urshape coordinates are the frame the transforms
  * f_i start from, which is the reference instance's frame when it has the identity). */
struct PCL_SYMMETRY_FILTERS_EXPORT EditSource
{
  /** A global instance id (on an instance) or a set id (on the urshape). */
  int id = 0;
  /** true: \a id is a set id and the edit is given in urshape coordinates. */
  bool on_urshape = false;

  /** An edit made on the instance with global id \a instance_id. */
  static EditSource
  instance (int instance_id)
  {
    return EditSource{instance_id, false};
  }

  /** An edit made on the urshape of the set with id \a set_id. */
  static EditSource
  urshape (int set_id)
  {
    return EditSource{set_id, true};
  }
};

/** \brief The region an edit touches on its source: a brush (a ball) or a set of points.
  *
  * A brush: \a centre (metres, in the source's frame: the cloud's frame for an instance,
  * urshape coordinates for an urshape) and \a radius (metres, > 0). A point set: \a indices
  * into the cloud, all points of the source instance (a point set cannot be given on an
  * urshape, which has no points of its own). */
struct PCL_SYMMETRY_FILTERS_EXPORT EditRegion
{
  /** true: a brush; false: a point set. */
  bool is_brush = true;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero ();
  float radius = 0.0f;
  std::vector<int> indices;

  /** A brush at \a centre with \a radius (see the struct documentation). */
  static EditRegion
  brush (const Eigen::Vector3f& centre, float radius)
  {
    EditRegion region;
    region.is_brush = true;
    region.centre = centre;
    region.radius = radius;
    return region;
  }

  /** The points \a indices of the source instance. */
  static EditRegion
  points (std::vector<int> indices)
  {
    EditRegion region;
    region.is_brush = false;
    region.indices = std::move (indices);
    return region;
  }
};

/** \brief The points one edit changed in one instance. */
struct PCL_SYMMETRY_FILTERS_EXPORT InstanceEdit
{
  /** The global instance id. */
  int instance_id = 0;
  /** The cloud indices changed in this instance, ascending. */
  std::vector<int> indices;
};

/** \brief What one edit (or one undo) changed. */
struct PCL_SYMMETRY_FILTERS_EXPORT EditResult
{
  /** false when a precondition failed (logged with PCL_ERROR); nothing was changed then and
    * nothing was added to the history. */
  bool success = false;
  EditKind kind = EditKind::color;
  /** One entry per instance of the edited set, in the set's order (empty indices where the
    * corresponding region holds no point). */
  std::vector<InstanceEdit> instances;
  /** The number of points changed over all instances. */
  std::size_t num_changed = 0;
  /** Deletion edits (and their undo) only: the indices of the points not deleted after the
    * edit, ascending; empty for the other kinds. */
  std::vector<int> kept_indices;
};

/** \brief Apply an edit made on one instance (or on the urshape) to all instances of its set.
  *
  * The editor edits the cloud given to setInputCloud () in place. An edit names its source
  * (EditSource: an instance, or the urshape of a set) and a region on it (EditRegion). For
  * every instance j of the source's set, the map source -> j is T_j = f_j f_i^-1 for a source
  * instance i, and f_j for a source urshape (f = urshape -> instance, SymmetrySet transforms;
  * mirrored instances, det = -1, included). The region of instance j is found as follows:
  *
  *  - brush (centre c, radius r): the points of instance j within r * s_j / s_i of T_j (c),
  *    where s are the uniform scales of the transforms (1 for rigid symmetries); on the source
  *    instance itself this is the brush as given. Points outside every instance are never
  *    touched.
  *  - point set P of instance i: on instance i exactly P; on instance j != i the points of
  *    instance j within the match radius rho_j of some T_j (p), p in P (the union of small
  *    balls around the mapped points). rho_j = setMatchRadius () * s_j / s_i when set, else
  *    automatic: the larger of instance j's median point spacing and instance i's scaled by
  *    s_j / s_i (so a sparser copy still gets a closed region; the region grows by about
  *    one point spacing at its border).
  *
  * The edits: paint () sets r g b, setLabel () the label, translate () moves a region by a
  * vector v given in the source's frame (instance j moves by L_j v, L_j the linear part of T_j,
  * so a mirrored copy moves mirrored), displace () carries a per-point displacement field of
  * a point set (each point of instance j gets L_j d(p) of the nearest mapped source point p),
  * remove () marks the regions deleted: deleted points stay in the cloud (indices stay valid)
  * and are skipped by later edits; getKeptIndices () gives the rest. Deleted points are never
  * dropped silently: nothing outside the edited regions is ever removed.
  *
  * Every successful edit is pushed on a history (the changed indices and their previous point
  * values), also one that changed no point (a stroke beside the instances), so one undo ()
  * takes back one stroke; undo () restores the last one bit for bit. A kd-tree over the cloud (PointKdTree) is
  * built once, on the first edit; a brush stroke is then a few radius searches. Geometry edits
  * (translate, displace and their undo) mark it stale; it is rebuilt on the next edit.
  *
  * Frames: by default the cloud is in the SymmetrySet's local frame (file coordinates -
  * offset), the frame its transforms are in. setCloudInFileFrame (true) says the cloud is in
  * file coordinates: the transforms are then used as SymmetrySet::toFileFrame () gives them.
  *
  * Point types (explicitly instantiated): pcl::PointXYZ, pcl::PointXYZRGB,
  * pcl::PointXYZRGBNormal, pcl::PointXYZRGBL, pcl::PointXYZL; other types need
  * PCL_SYMMETRY_NO_PRECOMPILE. Normals are left unchanged by geometry edits.
  *
  * \code
  * pcl_symmetry::SymmetryEditor<pcl::PointXYZRGB> editor;
  * editor.setInputCloud (cloud);      // pcl::PointCloud<pcl::PointXYZRGB>::Ptr, edited in place
  * editor.setSymmetrySet (symmetry);  // with point_indices, same frame as the cloud
  * const auto stroke = pcl_symmetry::EditRegion::brush (clicked_point, 0.2f);
  * pcl_symmetry::EditResult result =
  *     editor.paint (pcl_symmetry::EditSource::instance (window_id), stroke, 255, 0, 0);
  * if (result.success)
  *   std::cout << result.num_changed << " points painted in " << result.instances.size ()
  *             << " windows\n";
  * editor.undo ();                    // the cloud is back, bit for bit
  * \endcode
  *
  * Errors: the edits and undo () never throw; a failed precondition logs PCL_ERROR and returns
  * success == false, leaving the cloud and the history unchanged: no or empty cloud, a
  * SymmetrySet that fails validate () against the cloud (an index beyond the cloud, ...), an
  * instance without point indices, a non-invertible transform, a source that names no
  * instance / set, a brush radius that is not > 0 and finite, a non-finite centre or vector,
  * a point set on an urshape or with an index outside the source instance, a displacement
  * field not parallel to its point set, or paint () / setLabel () on a point type without
  * r g b / label. undo () with an empty history returns success == false without an error.
  * Setters throw ParameterError.
  */
template <typename PointT>
class SymmetryEditor
{
public:
  using Ptr = pcl::shared_ptr<SymmetryEditor<PointT>>;
  using ConstPtr = pcl::shared_ptr<const SymmetryEditor<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;
  using PointCloudPtr = typename PointCloud::Ptr;
  using PointCloudConstPtr = typename PointCloud::ConstPtr;

  /** Defaults: match radius 0 (automatic), cloud in the local frame, history limit 0
    * (unlimited). */
  SymmetryEditor () = default;

  /** \brief The cloud to edit, in place. Resets the kd-tree, the deletions and the history. */
  void
  setInputCloud (const PointCloudPtr& cloud);

  PointCloudConstPtr
  getInputCloud () const
  {
    return cloud_;
  }

  /** \brief The symmetry of the cloud (instances with point_indices into it). Resets the
    * deletions and the history. */
  void
  setSymmetrySet (const SymmetrySet& symmetry);

  const SymmetrySet&
  getSymmetrySet () const
  {
    return symmetry_;
  }

  /** \brief The radius (metres, in the source's units) around each mapped point of a point set
    * within which points of another instance correspond to it. 0 = automatic (see the class
    * documentation). \throws ParameterError when negative or not finite. */
  void
  setMatchRadius (double radius);

  double
  getMatchRadius () const
  {
    return match_radius_;
  }

  /** \brief true: the cloud is in file coordinates (use SymmetrySet::toFileFrame () of the
    * transforms); false (default): in the SymmetrySet's local frame. */
  void
  setCloudInFileFrame (bool file_frame);

  bool
  getCloudInFileFrame () const
  {
    return file_frame_;
  }

  /** \brief Keep at most \a limit edits in the history (the oldest go first); 0 = unlimited
    * (the default). */
  void
  setHistoryLimit (std::size_t limit);

  std::size_t
  getHistoryLimit () const
  {
    return history_limit_;
  }

  /** \brief The points every instance of the source's set would get for \a region, without
    * editing anything (e.g. to highlight a brush before it is applied). kind is color. */
  EditResult
  findCorrespondingRegions (const EditSource& source, const EditRegion& region);

  /** \brief Set r g b of the region on every instance of the set (alpha is kept). */
  EditResult
  paint (const EditSource& source, const EditRegion& region, std::uint8_t r, std::uint8_t g,
         std::uint8_t b);

  /** \brief Set the label of the region on every instance of the set. */
  EditResult
  setLabel (const EditSource& source, const EditRegion& region, std::uint32_t label);

  /** \brief Move the region by \a offset (metres, in the source's frame); instance j moves by
    * L_j offset. */
  EditResult
  translate (const EditSource& source, const EditRegion& region, const Eigen::Vector3f& offset);

  /** \brief Carry a displacement field: \a displacements[k] (metres, source frame) moves
    * point \a indices[k] of the source instance; every other instance's corresponding point
    * moves by L_j times the displacement of its nearest mapped source point. */
  EditResult
  displace (const EditSource& source, const std::vector<int>& indices,
            const std::vector<Eigen::Vector3f>& displacements);

  /** \brief Mark the region deleted on every instance of the set; kept_indices is filled. */
  EditResult
  remove (const EditSource& source, const EditRegion& region);

  /** \brief Undo the last edit in the history: the changed points get their previous values
    * (bit for bit), deleted points are kept again. \return what was restored (the undone
    * edit's kind and indices); success == false when the history is empty. */
  EditResult
  undo ();

  /** \return the number of edits undo () can take back. */
  std::size_t
  historySize () const
  {
    return history_.size ();
  }

  /** \brief Forget the history (the edits stay applied). */
  void
  clearHistory ()
  {
    history_.clear ();
  }

  /** \return the indices of the points not deleted, ascending (all points before any
    * remove ()). */
  std::vector<int>
  getKeptIndices () const;

  /** \return true when point \a index is marked deleted. */
  bool
  isDeleted (int index) const;

private:
  /** One instance of the flattened symmetry set. */
  struct InstanceInfo
  {
    int id = 0;
    std::size_t set = 0;
    Eigen::Matrix4d transform = Eigen::Matrix4d::Identity (); ///< in the cloud's frame
    double scale = 1.0;
    double spacing = 0.0; ///< median point spacing, metres
    PCL_MAKE_ALIGNED_OPERATOR_NEW
  };

  /** An applied edit: what undo () needs. */
  struct HistoryEntry
  {
    EditResult result;           ///< the instances and indices changed (kept_indices empty)
    std::vector<int> indices;    ///< all changed indices, in the order of previous
    std::vector<PointT, Eigen::aligned_allocator<PointT>> previous; ///< empty for deletions
    bool geometry = false;
  };

  /** Validate the input and build the per-point instance table, the instance transforms and
    * spacings, and (when stale) the kd-tree. Logs and returns false on failure. */
  bool
  initCompute (const char* where);

  /** Check the source and region; fill the source's instance slot (or -1 for an urshape) and
    * set slot. Logs and returns false on failure. */
  bool
  checkEdit (const char* where, const EditSource& source, const EditRegion* region,
             int& source_slot, std::size_t& set) const;

  /** The map source -> instance slot \a target, cloud frame. */
  Eigen::Matrix4d
  sourceToTarget (int source_slot, std::size_t target) const;

  /** The scale of the source (1 for an urshape). */
  double
  sourceScale (int source_slot) const;

  /** The points of instance slot \a target within \a radius of \a centre, not deleted,
    * appended to \a out. */
  void
  collectBall (const Eigen::Vector3f& centre, float radius, std::size_t target,
               std::vector<int>& out) const;

  /** The region on every instance of the set; one list per instance, ascending. */
  void
  correspondingRegions (int source_slot, std::size_t set, const EditRegion& region,
                        std::vector<std::vector<int>>& per_instance) const;

  /** Record and apply a point-value edit: \a change (index, point) edits one point. */
  template <typename Change>
  EditResult
  applyPointEdit (EditKind kind, std::size_t set, std::vector<std::vector<int>>& per_instance,
                  bool geometry, const Change& change);

  /** The matching radius for points of the source mapped onto instance slot \a target. */
  double
  matchRadius (int source_slot, std::size_t target) const;

  void
  pushHistory (HistoryEntry entry);

  PointCloudPtr cloud_;
  SymmetrySet symmetry_;
  double match_radius_ = 0.0;
  bool file_frame_ = false;
  std::size_t history_limit_ = 0;

  bool prepared_ = false;
  bool tree_stale_ = true;
  std::vector<InstanceInfo, Eigen::aligned_allocator<InstanceInfo>> instances_;
  /** Per set, the slots of its instances in instances_, in the set's order. */
  std::vector<std::vector<std::size_t>> set_slots_;
  /** Per point: the slot of its instance, -1 = none. */
  std::vector<int> slot_of_point_;
  std::vector<std::uint8_t> deleted_;
  /** Tree over the finite points; tree_index_[k] = the cloud index of tree point k. */
  std::unique_ptr<PointKdTree> tree_;
  std::vector<int> tree_index_;
  std::deque<HistoryEntry> history_;

public:
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace pcl_symmetry

#if defined(PCL_NO_PRECOMPILE) || defined(PCL_SYMMETRY_NO_PRECOMPILE)
#include <pcl_symmetry/filters/impl/symmetry_editor.hpp>
#endif
