/* A GTK 3 window that opens a modal dialog at start, as apps do with a "tip of the day". The
 * dialog is one button that fills it: a click closes it. Prints "dialog shown" when it maps
 * and "dialog closed" when it goes. For the test that the keyboard comes back to the
 * dialog's own window at once. */
#include <gtk/gtk.h>
#include <stdio.h>

static void on_clicked(GtkButton* button, gpointer dialog) {
    (void)button;
    gtk_widget_destroy(GTK_WIDGET(dialog));
    printf("dialog closed\n");
    fflush(stdout);
}

static void on_dialog_map(GtkWidget* dialog, gpointer data) {
    (void)dialog;
    (void)data;
    printf("dialog shown\n");
    fflush(stdout);
}

static gboolean open_dialog(gpointer window) {
    GtkWidget* dialog = gtk_dialog_new();
    gtk_window_set_title(GTK_WINDOW(dialog), "tip of the day");
    gtk_window_set_transient_for(GTK_WINDOW(dialog), GTK_WINDOW(window));
    gtk_window_set_modal(GTK_WINDOW(dialog), TRUE);
    gtk_window_set_default_size(GTK_WINDOW(dialog), 300, 160);
    GtkWidget* button = gtk_button_new_with_label("Did you know? A click closes this.");
    gtk_widget_set_vexpand(button, TRUE);
    gtk_widget_set_hexpand(button, TRUE);
    g_signal_connect(button, "clicked", G_CALLBACK(on_clicked), dialog);
    gtk_box_pack_start(GTK_BOX(gtk_dialog_get_content_area(GTK_DIALOG(dialog))), button, TRUE, TRUE,
                       0);
    g_signal_connect(dialog, "map", G_CALLBACK(on_dialog_map), NULL);
    gtk_widget_show_all(dialog);
    return G_SOURCE_REMOVE;
}

int main(int argc, char** argv) {
    gtk_init(&argc, &argv);
    GtkWidget* window = gtk_window_new(GTK_WINDOW_TOPLEVEL);
    gtk_window_set_title(GTK_WINDOW(window), "gtk-dialog");
    gtk_window_set_default_size(GTK_WINDOW(window), 480, 300);
    g_signal_connect(window, "destroy", G_CALLBACK(gtk_main_quit), NULL);
    gtk_container_add(GTK_CONTAINER(window), gtk_label_new("the window under the dialog"));
    gtk_widget_show_all(window);
    g_timeout_add(300, open_dialog, window);
    gtk_main();
    return 0;
}
