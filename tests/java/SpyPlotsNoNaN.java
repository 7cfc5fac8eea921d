// What lcm-spy (LCM 1.3.1) plots of a progress_v2_t field: feeds its own structure viewer
// (lcm.spy.ObjectPanel, drawn off-screen) a run whose infeasible evaluations carry total_energy
// NaN, as ttsep publishes them, and the same run with 0.0 there, as version 1 published them.
// With NaN the viewer adds no point for an infeasible evaluation and the chart's range stays on
// the energies; with 0.0 it plotted 0 and its range reached down to 0. Prints
//   nan: points=<n> min=<y> max=<y>   zero: points=<n> min=<y> max=<y>
// and exits 0 when both are as described, 1 otherwise. In package lcm.spy to reach the viewer's
// package-private sparkline data, which lcm-spy offers no other way to read.
//   usage: java -Djava.awt.headless=true -cp lcm.jar:ttsep_lcmtypes.jar:jchart2d.jar:. lcm.spy.SpyPlotsNoNaN
package lcm.spy;

import info.monitorenter.gui.chart.ITrace2D;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import javax.swing.JScrollPane;

public class SpyPlotsNoNaN {
  // Feasible energies, and an infeasible evaluation (published as `infeasible`) between them.
  static final double[] RUN = {-1, 9600.0, -1, 9550.0, -1, -1, 9534.5};

  static ITrace2D plot(double infeasible) {
    ObjectPanel panel = new ObjectPanel("TTSEP_PROGRESS", new ChartData(0));
    panel.setSize(1000, 3000);
    JScrollPane scroll = new JScrollPane(panel);  // the viewer draws sparklines for what is in view
    scroll.setSize(1000, 3000);
    scroll.getViewport().setSize(1000, 3000);
    panel.setViewport(scroll.getViewport());
    BufferedImage image = new BufferedImage(1000, 3000, BufferedImage.TYPE_INT_RGB);
    long utime = 0;
    for (double e : RUN) {
      ttsep.progress_v2_t m = new ttsep.progress_v2_t();
      m.run_id = m.scenario = m.strategy = "";
      m.train_energy = new double[0];
      m.train_names = new String[0];
      m.s = new double[0][0];
      m.feasible = e >= 0;
      m.total_energy = m.feasible ? e : infeasible;
      // What ObjectPanel.setObject stores; setObject itself then asks for its window, which a
      // headless test has not.
      panel.o = m;
      panel.utime = utime += 100000;
      Graphics2D g = image.createGraphics();
      panel.paint(g);
      g.dispose();
    }
    for (ObjectPanel.Section s : panel.sections) {
      ObjectPanel.SparklineData d = s.sparklines.get("total_energy");
      if (d != null && d.chart != null) return d.chart.getTraces().first();
    }
    return null;
  }

  public static void main(String[] args) {
    ITrace2D nan = plot(Double.NaN), zero = plot(0.0);
    if (nan == null || zero == null) {
      System.out.println("no total_energy sparkline");
      System.exit(1);
    }
    System.out.println("nan: points=" + nan.getSize() + " min=" + nan.getMinY() + " max=" + nan.getMaxY()
        + "   zero: points=" + zero.getSize() + " min=" + zero.getMinY() + " max=" + zero.getMaxY());
    // The viewer's first message only creates the sparkline; the 3 feasible ones come later.
    boolean ok = nan.getSize() == 3 && nan.getMinY() == 9534.5 && nan.getMaxY() == 9600.0
        && zero.getSize() == 6 && zero.getMinY() == 0.0;
    System.exit(ok ? 0 : 1);
  }
}
