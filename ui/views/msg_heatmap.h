// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/heatmap_image.h"
#include "ui/views/segment_overlay.h"
#include "ui/workers/newest_job.h"

#include <QWidget>

#include <climits>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

class QPainter;

namespace motioncuts {

class BandedMatrix;

/// The motion similarity graph W as an image (the paper's Fig. 5 / Fig. 8 B): row i, column
/// j is W(i, j) over working frames, frame i growing downwards and j to the right, coloured
/// with viridis (linear or log) and a legend. Each segment's diagonal block is outlined in
/// its colour; ground-truth cuts are circles on both axes with faint dashed lines, reported
/// cuts squares. The image is built once per graph/scale change (HeatmapImage; on the thread
/// pool for a graph of more than kSynchronousEntries band entries, heatmapReady() when shown)
/// and painting only scales that cached image and draws the overlays, so repaints stay cheap
/// at any length. Frame numbers in the API are source frame numbers.
class MsgHeatmap : public QWidget {
    Q_OBJECT
public:
    /// Graphs up to this many band entries (N x (band + 1)) are drawn at once, ~4 ms.
    static constexpr std::size_t kSynchronousEntries = std::size_t(4) << 20;

    explicit MsgHeatmap(QWidget* parent = nullptr);

    /// Shares ownership of `w`; frameNumbers[k] is the source frame of working frame k
    /// (ascending, size w->size()). Null clears the view. Throws std::invalid_argument on a
    /// size mismatch.
    void setGraph(std::shared_ptr<const BandedMatrix> w, std::vector<int> frameNumbers);
    void setOverlay(const SegmentOverlay& overlay);
    void setLogScale(bool logScale);
    void setPlayhead(int frame); ///< source frame; INT_MIN hides the cross

    bool logScale() const { return m_logScale; }
    const HeatmapImage& heatmap() const { return m_heatmap; }
    /// Where the matrix is drawn (square) in widget coordinates.
    QRectF imageRect() const;
    /// Widget point at the centre of cell (working row i, working column j).
    QPointF cellCentre(int row, int column) const;

    QSize sizeHint() const override { return {520, 480}; }
    QSize minimumSizeHint() const override { return {200, 180}; }

signals:
    /// Mouse over cell (source frame of row i, source frame of column j, exact W(i, j)).
    void hovered(int frameI, int frameJ, double value);
    /// The mouse left the matrix.
    void hoverEnded();
    /// Click: seek to the column's source frame (the x axis).
    void seekRequested(int frame);
    /// The image of the current graph and scale is on screen.
    void heatmapReady();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebuild();
    void install(std::uint64_t job, HeatmapImage image);
    bool cellAt(const QPointF& pos, int& row, int& column) const;
    /// Working-frame position of the boundary before source frame `frame` (0 .. N).
    double edgeBefore(int frame) const;
    /// Widget offset along an axis of working-frame position `index` (0 .. N).
    double axisOffset(double index) const;
    void drawLegend(QPainter& p, const QRectF& area) const;
    void drawAxes(QPainter& p, const QRectF& r) const;

    std::shared_ptr<const BandedMatrix> m_w;
    std::vector<int> m_frames;
    SegmentOverlay m_overlay;
    bool m_hasOverlay = false;
    bool m_logScale = false;
    int m_playhead = INT_MIN;
    HeatmapImage m_heatmap;
    NewestJob m_build; ///< the latest rebuild(); an older one's image is dropped
    mutable QImage m_scaled; // m_heatmap's image at the current on-screen size
    QImage m_legendBar;
    int m_lastHoverRow = -1, m_lastHoverColumn = -1;
};

} // namespace motioncuts
