/**
 * @class   vtkPeelStack
 * @brief   an ordered set of peels applied one after the other
 *
 * vtkPeelStack holds the peels that vtkPeelVolumeMapper and
 * vtkPeelDeformFilter apply to one volume, in the order they were added
 * (DESIGN.md §3.5, several peels at once). The order is the rule where boxes
 * overlap: each peel applies to the volume as the peels added before it
 * left it, so a later peel samples through the earlier ones and can open
 * the floor, or the flap, of an earlier peel. Without overlap the order
 * does not matter.
 *
 * A peel is held once (adding it again is an error) and at most
 * GetMaximumNumberOfPeels() peels are held. The stack's modification time
 * follows its peels' (placement, angle, template matrix).
 *
 * @sa
 * vtkPeel vtkPeelVolumeMapper vtkPeelDeformFilter
 */

#ifndef vtkPeelStack_h
#define vtkPeelStack_h

#include "PeelAwayFiltersModule.h" // For export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // For vtkSmartPointer

#include <string> // For std::string
#include <vector> // For std::vector

#ifndef __VTK_WRAP__
#include "vtkPeelSamplingRules.h" // For vtkPeelMath::PeelStage
#endif

class vtkPeel;

class PEELAWAYFILTERS_EXPORT vtkPeelStack : public vtkObject
{
public:
  static vtkPeelStack* New();
  vtkTypeMacro(vtkPeelStack, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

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
   * The bounds of everything the stack can show of a volume with the given
   * bounds: each peel's vtkPeel::GetPeeledBounds applied to what the peels
   * below it can show.
   */
  void GetPeeledBounds(const double volumeBounds[6], double bounds[6]);

#ifndef __VTK_WRAP__
  /**
   * The peels as stages of vtkPeelMath::SamplePeeledStack, in order (their
   * templates' values are referenced, not copied: the peels must outlive
   * the stages' use). Peels without a usable matrix or template are left
   * out; problems, if given, gets one sentence for each.
   */
  std::vector<vtkPeelMath::PeelStage> GetStages(std::vector<std::string>* problems = nullptr);
#endif

protected:
  vtkPeelStack();
  ~vtkPeelStack() override;

private:
  vtkPeelStack(const vtkPeelStack&) = delete;
  void operator=(const vtkPeelStack&) = delete;

  std::vector<vtkSmartPointer<vtkPeel>> Peels;
};

#endif
