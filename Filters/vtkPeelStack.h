/**
 * @class   vtkPeelStack
 * @brief   an ordered set of peels applied one after the other
 *
 * vtkPeelStack holds the peels that vtkPeelVolumeMapper and
 * vtkPeelDeformFilter apply to one volume, in the order they were added
 * (docs/DESIGN.md §3.5, several peels at once). The order is the rule where boxes
 * overlap: each peel applies to the volume as the peels added before it
 * left it, so a later peel samples through the earlier ones and can open
 * the floor, or the flap, of an earlier peel. Without overlap the order
 * does not matter.
 *
 * A peel is held once (adding it again is an error) and at most
 * GetMaximumNumberOfPeels() peels are held. The stack's modification time
 * follows its peels' (placement, angle, template matrix). Its membership
 * (which peels, in which order) has a time of its own and fires
 * MembershipChangedEvent: vtkPeelVolumeMapper rebuilds its shader on it,
 * and never when a peel is merely moved or animated.
 *
 * One stack can be shared: vtkPeelVolumeMapper::SetPeels,
 * vtkPeelDeformFilter::SetPeels and vtkPeelRepresentation::SetPeels take
 * it, so that the peels a widget adds are the ones rendered and resampled.
 *
 * @sa
 * vtkPeel vtkPeelVolumeMapper vtkPeelDeformFilter vtkPeelRepresentation
 */

#ifndef vtkPeelStack_h
#define vtkPeelStack_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkCommand.h"            // For vtkCommand::UserEvent
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string
#include <vector> // For std::vector

#ifndef __VTK_WRAP__
#include "vtkPeelSamplingRules.h" // For vtkPeelMath::PeelStage
#endif

class vtkMatrix4x4;
class vtkPeel;

class PEELAWAYFILTERS_EXPORT vtkPeelStack : public vtkObject
{
public:
  static vtkPeelStack* New();
  vtkTypeMacro(vtkPeelStack, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Fired when a peel is added or removed (and only then; not when a peel
   * is moved, turned or animated).
   */
  enum EventIds
  {
    MembershipChangedEvent = vtkCommand::UserEvent + 3101
  };

  /// How many peels a stack holds at most (8).
  static int GetMaximumNumberOfPeels() { return 8; }

  /**
   * Adds a peel on top of the others. A null peel, a peel already in the
   * stack or one beyond GetMaximumNumberOfPeels() is refused with an error
   * (returns false).
   */
  bool AddPeel(vtkPeel* peel);

  /// Removes a peel (nothing happens if it is not in the stack).
  void RemovePeel(vtkPeel* peel);

  /// Removes every peel.
  void RemoveAllPeels();

  /// Makes the stack hold exactly this peel (none for null).
  void SetPeel(vtkPeel* peel);

  /// The number of peels.
  int GetNumberOfPeels() { return static_cast<int>(this->Peels.size()); }

  /// The i-th peel in the order of application (0 first), or null.
  vtkPeel* GetPeel(int i);

  /// The index of a peel, or -1.
  int IndexOf(vtkPeel* peel);

  /**
   * The stack's time, its peels' and their template matrices': whatever
   * changes what the stack does to a volume.
   */
  vtkMTimeType GetMTime() override;

  /**
   * The time of the last change of membership (a peel added or removed),
   * whatever the peels did since.
   */
  vtkMTimeType GetMembershipTime() { return this->MembershipTime.GetMTime(); }

  /**
   * The bounds of everything the stack can show of a volume with the given
   * bounds: each peel's vtkPeel::GetPeeledBounds applied to what the peels
   * below it can show.
   */
  void GetPeeledBounds(const double volumeBounds[6], double bounds[6]);

  /**
   * As GetPeeledBounds, with each peel's
   * vtkPeel::GetViewIndependentPeeledBounds: what the stack can show from
   * any view (a renderer's clipping range must hold it).
   */
  void GetViewIndependentPeeledBounds(const double volumeBounds[6], double bounds[6]);

  /**
   * The pre-image of a box: the bounds of every point the stack reads to
   * fill it, the box itself and, inside each template box, the points'
   * sources through the peels, from the top peel down (what peel k reads is
   * what the peels below it must show). A curling peel's sources are its
   * whole box. Peels without a usable matrix are left out, as GetStages
   * leaves them out.
   */
  void GetSourceBounds(const double box[6], double bounds[6]);

  ///@{
  /**
   * GetPeeledBounds, GetSourceBounds and the union of the usable peels'
   * template boxes (empty bounds, min > max, without one) in another frame
   * of data space: the bounds given and returned are axis-aligned there,
   * and dataToFrame takes data space, where the peels are, to it. For an
   * image with a direction matrix that frame is its grid space (origin +
   * index * spacing), where its extent is axis-aligned.
   */
  void GetPeeledBounds(const double volumeBounds[6], double bounds[6], vtkMatrix4x4* dataToFrame);
  void GetSourceBounds(const double box[6], double bounds[6], vtkMatrix4x4* dataToFrame);
  void GetTemplateBounds(double bounds[6], vtkMatrix4x4* dataToFrame);
  ///@}

#ifndef __VTK_WRAP__
  /**
   * The peels as stages of vtkPeelMath::SamplePeeledStack, in order (their
   * templates' values are referenced, not copied: the peels must outlive
   * the stages' use). Peels without a usable matrix or template are left
   * out; problems, if given, gets one sentence for each.
   */
  std::vector<vtkPeelMath::PeelStage> GetStages(std::vector<std::string>* problems = nullptr);

  /**
   * For the stack's owners (vtkPeelVolumeMapper, vtkPeelDeformFilter):
   * makes held hold stack (a reference; null releases it) and observe it,
   * so that owner->Modified() is called on each MembershipChangedEvent;
   * observer is the observer's tag. Returns whether held changed.
   */
  static bool Hold(
    vtkObject* owner, vtkPeelStack*& held, unsigned long& observer, vtkPeelStack* stack);
#endif

protected:
  vtkPeelStack();
  ~vtkPeelStack() override;

private:
  vtkPeelStack(const vtkPeelStack&) = delete;
  void operator=(const vtkPeelStack&) = delete;

  /// Records and announces a change of membership.
  void MembershipChanged();

  /// Applies one of vtkPeel's bounds functions peel by peel, in order.
  void GrowBounds(const double volumeBounds[6], double bounds[6],
    void (vtkPeel::*grow)(const double[6], double[6]));

  std::vector<vtkSmartPointer<vtkPeel>> Peels;
  vtkTimeStamp MembershipTime;
};

#endif
